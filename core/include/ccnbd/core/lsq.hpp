// Small dense least squares through Eigen (issue 29): the polynomial fits of the FEM (the iso-K
// front's K profile, the minimum of Y*(alpha), the compliance curve U(a)). Column-pivoting
// Householder QR of the Vandermonde matrix: the normal equations, which square its condition
// number, are never formed.
#pragma once

#include <vector>

namespace ccnbd
{
/// Coefficients c_0..c_d of the least-squares polynomial y ~ sum_k c_k t^k in the scaled
/// variable t = (x - shift)/scale, d = min(deg, n - 1) (n = x.size(); d = 0 for deg < 0).
/// Empty for n = 0. Throws std::invalid_argument when x and y differ in length or scale = 0.
std::vector<double> polyfit_qr(const std::vector<double>& x,
                               const std::vector<double>& y,
                               int                        deg,
                               double                     shift = 0,
                               double                     scale = 1);

/// Least squares x ~ argmin ||A x - y|| of a dense system given by rows (every row the same
/// length), by column-pivoting QR. Throws std::invalid_argument on mismatched sizes.
std::vector<double> lstsq_qr(const std::vector<std::vector<double>>& rows,
                             const std::vector<double>&              y);

/// sum_k c_k t^k (Horner).
double polyval(const std::vector<double>& c, double t);
} // namespace ccnbd
