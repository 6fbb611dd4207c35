// Local density scaling for quasi-static loading (docs/dem-model.md Sect. 6, Eq. 21a), as PFC
// scales the inertial masses of its balls in quasi-static runs: the few particles whose own
// critical step (Eq. 21) lies below a quantile of all of them get their inertia raised to meet
// it, so the time step is set by that quantile instead of the stiffest, lightest particle.
#pragma once

#include "ccnbd/dem/state.hpp"

#include <vector>

namespace ccnbd::dem
{
/// What the scaling did, for summary.json.
struct DensityScaling
{
  double quantile            = 0; ///< 0: off
  long   scaled_particles    = 0; ///< particles whose inertia was raised
  double max_factor          = 1; ///< largest inertia factor [-]
  double added_mass_fraction = 0; ///< added inertial mass over the specimen's mass [-]
  double dt_unscaled         = 0; ///< critical step before the scaling [s]
};

/// Scales mass and moment of inertia of every particle i with limits[i] < t_q by
/// (t_q / limits[i])^2, t_q the quantile-th quantile of limits (lower order statistic, index
/// floor(quantile (n - 1)) of the sorted limits): afterwards no particle's limit lies below
/// t_q. quantile 0 changes nothing. Gravity is absent, so only the inertia changes.
DensityScaling scale_density(ParticleStore& p, const std::vector<double>& limits, double quantile);
} // namespace ccnbd::dem
