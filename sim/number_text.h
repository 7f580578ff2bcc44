// The shortest decimal text that reads back to the same double (0.3, not
// 0.29999999999999999): config keys, error messages and LAMMPS decks.
#pragma once

#include <string>

namespace drumseg::sim {

std::string shortest_text(double v);

}  // namespace drumseg::sim
