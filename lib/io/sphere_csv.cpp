#include "io/sphere_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "io/text_file.hpp"

namespace triax::io {
dem::ParticleSet read_sphere_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sphere CSV file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file, expected a header x,y,z,r[,fraction]");
  const auto header = split_csv_line(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int cx = column("x"), cy = column("y"), cz = column("z"), cr = column("r"), cf = column("fraction");
  if (cx < 0 || cy < 0 || cz < 0 || cr < 0)
    throw InputError(path + ":1: the header must name the columns x, y, z and r (m); fraction is optional");

  dem::ParticleSet ps;
  std::vector<int> fraction;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split_csv_line(line);
    const auto value = [&](int c, const char* name) {
      if (c >= static_cast<int>(cells.size()))
        throw InputError(path + ":" + std::to_string(number) + ": column " + name + " is missing");
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
        throw InputError(path + ":" + std::to_string(number) + ": column " + name + " = '" + cells[c] +
                         "' is not a finite number");
      return v;
    };
    const double r = value(cr, "r");
    if (!(r > 0))
      throw InputError(path + ":" + std::to_string(number) + ": r = " + cells[cr] +
                       " is outside the allowed range (0, inf) m");
    ps.add(dem::Vec3(value(cx, "x"), value(cy, "y"), value(cz, "z")), r, dem::Fraction::coarse);
    if (cf >= 0) {
      const double f = value(cf, "fraction");
      if (f != 0 && f != 1)
        throw InputError(path + ":" + std::to_string(number) + ": fraction = " + cells[cf] +
                         " must be 0 (coarse) or 1 (fine)");
      fraction.push_back(static_cast<int>(f));
    }
  }
  if (ps.size() == 0) throw InputError(path + ": no spheres after the header");
  const auto [lo, hi] = std::minmax_element(ps.radius.begin(), ps.radius.end());
  const double split_radius = 0.5 * (*lo + *hi);
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const bool fine = cf >= 0 ? fraction[p] == 1 : (*lo != *hi && ps.radius[p] <= split_radius);
    ps.fraction[p] = fine ? dem::Fraction::fine : dem::Fraction::coarse;
  }
  return ps;
}

void write_sphere_csv(const std::string& path, const dem::ParticleSet& ps) {
  std::string text = "x,y,z,r,fraction\n";
  char buffer[160];
  for (std::size_t p = 0; p < ps.size(); ++p) {
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%d\n", ps.position[p][0], ps.position[p][1],
                  ps.position[p][2], ps.radius[p], static_cast<int>(ps.fraction[p]));
    text += buffer;
  }
  write_text_atomically(path, text);
}

}  // namespace triax::io
