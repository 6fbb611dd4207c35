// Validation specimens with closed-form stress intensity factors (issue 3 item 4), meshed with the
// gmsh C++ API (OpenCASCADE) under the same contract as the CCNBD meshes (mesh_contract.hpp):
// MSH 4.1 tetrahedra, SI units, crack plane y = 0, physical surface tags crack_face 10,
// ligament 11 (u_y = 0), symmetry_z 12 (u_z = 0), symmetry_x 13 (u_x = 0), load_patch 2,
// outer_surface 1; the front curves in 1D group front_curve_tag; the JSON sidecar of mesh_info.hpp.
//
//  * penny:      penny-shaped crack of radius a in a cylinder (axis y, radius Rc, half-height H)
//                under remote tension sigma on y = +-H; 1/8 model x, y, z >= 0.
//                K_I = 2 sigma sqrt(a/pi) (Sneddon 1946; Tada, Paris & Irwin 2000, p. 26.2).
//  * edge crack: straight-through edge crack of length a in a plate of width W, half-height H,
//                under tension sigma on y = +-H; half model y >= 0, plane strain (u_z = 0 on both
//                faces z = 0 and z = t). K_I = sigma sqrt(pi a) F(a/W) (Tada et al. 2000, p. 2.11).
//  * brazilian:  centrally cracked straight-through Brazilian disc (radius R, thickness B, crack
//                half-length a along the load line x) loaded over rim strips of half-width
//                `patch_half_width` at x = +-R; 1/8 model; optional plane strain (u_z = 0 on the
//                face z = B/2 as well). Small-crack limit K_I -> sigma_t sqrt(pi a),
//                sigma_t = 2P/(pi D B) (Atkinson et al. 1982).
//  * scb:        semi-circular bend specimen (Kuruppu et al. 2014, ISRM): half disc x >= 0 of
//                radius R, thickness B, straight-through notch of length a from the flat face
//                along y = 0, supports on the flat face at y = +-S (strips of half-width
//                `support_half_width`, tag support_patch: u_x = 0), load at the apex x = R over a
//                rim strip of half-width `patch_half_width`; 1/4 model y >= 0, z >= 0.
//                K_I = Y' P sqrt(pi a) / (2 R B) with Y' of scb_geometry_factor (Kuruppu 2014).
#pragma once

#include "ccnbd/meshes/mesh_contract.hpp"

#include <string>

namespace ccnbd::meshes
{
struct PennyCrackSpec
{
  double a        = 0.01; ///< crack radius [m]
  double Rc       = 0.10; ///< cylinder radius [m]
  double H        = 0.10; ///< half-height of the cylinder [m]
  double h_front  = 0.0;  ///< element size at the front [m] (0: a/12)
  double h_global = 0.0;  ///< element size far away [m] (0: Rc/4)
};

struct EdgeCrackSpec
{
  double W        = 0.10; ///< plate width [m]
  double a        = 0.03; ///< crack length [m]
  double H        = 0.30; ///< half-height [m]
  double t        = 0.03; ///< thickness of the (plane-strain) slab [m]
  double h_front  = 0.0;  ///< 0: a/12
  double h_global = 0.0;  ///< 0: W/4
};

struct BrazilianCrackSpec
{
  double R                = 0.05;  ///< disc radius [m]
  double B                = 0.02;  ///< thickness [m]
  double a                = 0.005; ///< crack half-length [m]
  double patch_half_width = 0.002; ///< half-width of each loaded rim strip (along y) [m]
  bool   plane_strain     = true;  ///< u_z = 0 on z = B/2 too (2D reference solution)
  double h_front          = 0.0;   ///< 0: a/10
  double h_global         = 0.0;   ///< 0: R/5
};

struct ScbSpec
{
  double R                  = 0.05;  ///< radius [m]
  double B                  = 0.03;  ///< thickness [m]
  double a                  = 0.015; ///< notch length [m]
  double S                  = 0.035; ///< half-span of the supports [m]
  double patch_half_width   = 0.002; ///< load strip half-width at the apex (along y) [m]
  double support_half_width = 0.002; ///< support strip half-width (along y) [m]
  double h_front            = 0.0;   ///< 0: a/10
  double h_global           = 0.0;   ///< 0: R/5
};

/// Each maker writes `msh_path` (MSH 4.1, ASCII) and sidecar_path(msh_path) (mesh_info.hpp) and
/// returns the sidecar's content. The front polyline runs over the model's part of the front
/// (n_front_points points, ordered from the symmetry plane z = 0 or x = 0 outwards).
/// Throws InputError naming the field for inconsistent sizes.
MeshInfo make_penny_crack_mesh(const PennyCrackSpec& spec,
                               const std::string&    msh_path,
                               int                   n_front_points = 33);
MeshInfo make_edge_crack_mesh(const EdgeCrackSpec& spec,
                              const std::string&   msh_path,
                              int                  n_front_points = 17);
MeshInfo make_brazilian_crack_mesh(const BrazilianCrackSpec& spec,
                                   const std::string&        msh_path,
                                   int                       n_front_points = 17);

MeshInfo make_scb_mesh(const ScbSpec& spec, const std::string& msh_path, int n_front_points = 17);

/// Y' of the ISRM SCB method (Kuruppu, Obara, Ayatollahi, Chong & Funatsu 2014, Eq. 3):
/// Y' = -1.297 + 9.516 s - (0.47 + 16.457 s) b + (1.071 + 34.401 s) b^2, s = S/R, b = a/R.
double scb_geometry_factor(double a_over_R, double S_over_R);

/// Tada's edge-crack factor F(a/W) = 1.12 - 0.231 r + 10.55 r^2 - 21.72 r^3 + 30.39 r^4 (0.5 %
/// for a/W <= 0.6; Tada, Paris & Irwin 2000, p. 2.11, after Brown & Srawley 1966).
double tada_edge_crack_factor(double a_over_W);

} // namespace ccnbd::meshes
