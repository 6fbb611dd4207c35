// A planar crack bounded by a polyline front in a cylinder, 1/8 model (x, y, z >= 0; axis y):
// the penny-crack validation specimen of validation_meshes.hpp (Sneddon 1946: K_I =
// 2 sigma sqrt(a/pi) for a circle of radius a under remote tension sigma on y = +-H) with any
// front, so that a front-shape iteration (fem/isok.hpp) can be checked on the penny: its iso-K
// front must stay a circle. Same tags as make_penny_crack_mesh (crack_face, ligament,
// symmetry_x, symmetry_z, load_patch on y = H, outer_surface; front curves front_curve_tag).
#pragma once

#include "ccnbd/meshes/crack_front.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"

#include <string>
#include <vector>

namespace ccnbd::meshes
{
struct PennyFrontSpec
{
  double Rc       = 0.10;  ///< cylinder radius [m]
  double H        = 0.10;  ///< half-height [m]
  double h_front  = 0.0;   ///< element size at the front [m] (0: 1/16 of the mean radius)
  double h_global = 0.0;   ///< far-field size [m] (0: Rc/8)
};

/// `front` (x, z) runs from the x axis (z = 0) to the z axis (x = 0), inside radius Rc/2 and
/// star-shaped about the origin. Writes `msh_path` (MSH 4.1) and its sidecar; the sidecar's
/// front is the polyline itself. Throws InputError naming the rule for a bad front.
MeshInfo make_penny_front_mesh(const PennyFrontSpec&      spec,
                               const std::vector<Point2>& front,
                               const std::string&         msh_path);
} // namespace ccnbd::meshes
