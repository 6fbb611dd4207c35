// Least-squares polynomials by QR (lsq.hpp).
#include "ccnbd/core/lsq.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <stdexcept>

namespace ccnbd
{
std::vector<double> polyfit_qr(const std::vector<double>& x,
                               const std::vector<double>& y,
                               int                        deg,
                               double                     shift,
                               double                     scale)
{
  if (x.size() != y.size())
    throw std::invalid_argument("polyfit_qr: " + std::to_string(x.size()) + " x values, " +
                                std::to_string(y.size()) + " y values");
  if (scale == 0)
    throw std::invalid_argument("polyfit_qr: scale = 0");
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  if (n == 0)
    return {};
  const Eigen::Index m = std::max<Eigen::Index>(1, std::min<Eigen::Index>(deg + 1, n));
  Eigen::MatrixXd    V(n, m);
  Eigen::VectorXd    b(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double t = (x[i] - shift) / scale;
    double       p = 1;
    for (Eigen::Index k = 0; k < m; ++k, p *= t)
      V(i, k) = p;
    b(i) = y[i];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

std::vector<double> lstsq_qr(const std::vector<std::vector<double>>& rows,
                             const std::vector<double>&              y)
{
  if (rows.size() != y.size())
    throw std::invalid_argument("lstsq_qr: " + std::to_string(rows.size()) + " rows, " +
                                std::to_string(y.size()) + " right-hand sides");
  if (rows.empty())
    return {};
  const Eigen::Index n = Eigen::Index(rows.size()), m = Eigen::Index(rows[0].size());
  Eigen::MatrixXd    A(n, m);
  Eigen::VectorXd    b(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    if (Eigen::Index(rows[i].size()) != m)
      throw std::invalid_argument("lstsq_qr: row " + std::to_string(i) + " has " +
                                  std::to_string(rows[i].size()) + " entries, row 0 " +
                                  std::to_string(m));
    for (Eigen::Index k = 0; k < m; ++k)
      A(i, k) = rows[i][k];
    b(i) = y[i];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

double polyval(const std::vector<double>& c, double t)
{
  double v = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it)
    v = v * t + *it;
  return v;
}
} // namespace ccnbd
