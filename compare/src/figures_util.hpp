// Helpers shared by figures.cpp and figures_fronts.cpp (private to compare/src).
#pragma once

#include "ccnbd/core/format.hpp"
#include "ccnbd/compare/figures.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace ccnbd::compare::figures_detail
{
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

inline std::string g9(double v)
{
  if (!std::isfinite(v))
    return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// Text for SVG/XML: the five special characters as entities.
inline std::string xml(const std::string& s)
{
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;"
                                                                              : std::string(1, c);
  return o;
}

inline std::string safe(const std::string& s)
{
  std::string o;
  for (char c : s)
    o += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return o;
}

inline Figure not_computed(const std::string& id, const std::string& title, const std::string& why)
{
  Figure f;
  f.id     = id;
  f.title  = title;
  f.reason = why;
  return f;
}

// The common end of every drawn figure: its SVG, the CSV behind it and the caption.
inline Figure drawn_figure(const std::string& id, const std::string& title, std::string svg,
                           std::string csv, std::string caption)
{
  Figure f;
  f.id      = id;
  f.title   = title;
  f.svg     = std::move(svg);
  f.csv     = std::move(csv);
  f.caption = std::move(caption);
  return f;
}

// The artifact `role` of `r` if it names an existing file, else "".
inline std::string artifact(const MethodResult& r, const std::string& role)
{
  const auto it = r.artifacts.find(role);
  return it != r.artifacts.end() && std::filesystem::exists(it->second) ? it->second : "";
}

// Why a DEM figure cannot be drawn: the g_method result's reason, or the missing file.
inline std::string missing_dem(const MethodResult& dem, const std::string& role)
{
  if (!dem.computed && !dem.reason.empty() && dem.artifacts.empty())
    return "no DEM run (g_method: " + dem.reason + ")";
  return "the DEM run left no " + role;
}

// Every k-th index so that at most `max_points` remain (the last one kept): SVG size only, the
// CSV keeps every row.
inline std::vector<std::size_t> thin(std::size_t n, std::size_t max_points = 400)
{
  std::vector<std::size_t> idx;
  const std::size_t        k = std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  for (std::size_t i = 0; i < n; i += k)
    idx.push_back(i);
  if (n && idx.back() != n - 1)
    idx.push_back(n - 1);
  return idx;
}

inline svg::Series series(const std::string& label, const std::vector<double>& x,
                   const std::vector<double>& y, double sx, double sy,
                   svg::Series::Style style = svg::Series::Style::line)
{
  svg::Series s;
  s.label = label;
  s.style = style;
  for (std::size_t i : thin(std::min(x.size(), y.size())))
  {
    s.x.push_back(sx * x[i]);
    s.y.push_back(sy * y[i]);
  }
  return s;
}

inline const MethodResult* find_result(const std::map<std::string, MethodResult>& res,
                                const std::string&                         key)
{
  const auto it = res.find(key);
  return it == res.end() ? nullptr : &it->second;
}
} // namespace ccnbd::compare::figures_detail
