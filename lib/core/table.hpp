#pragma once
// A numeric table with named columns and their units: the /history of a
// shear, the /consolidation path, a checkpoint's recorded rows. Every layer
// passes tables (protocols record them, io writes and reads them, report
// draws them), so the type lives below all of them.
#include <string>
#include <vector>

namespace triax::core {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::string> units;         // one per column
  std::vector<std::vector<double>> rows;  // one value per column each
};

}  // namespace triax::core
