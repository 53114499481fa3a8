// The text file of a `table` motion law: one row `t ux uy [omega]` per line, read into the
// core's MotionTableRow, with every refusal naming the file and the line.
#pragma once

#include "bodies/body_motion.hpp"

#include <string>
#include <vector>

namespace dsph::io {

// Rows `t ux uy [omega]` ([s], [m/s], [m/s], [rad/s]; omega 0 when left out), separated by
// blanks or single commas; `#` starts a comment and blank lines are ignored. Throws
// dsph::InputError naming the file (and the line where there is one) for a file that cannot
// be read, a row of fewer than 3 or more than 4 numbers, an empty field between commas, a
// word, NaN or infinity, a t not strictly above the previous row's, or a file with no rows.
std::vector<MotionTableRow> read_motion_table(const std::string& path);

} // namespace dsph::io
