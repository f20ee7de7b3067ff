// How the arena writes numbers: as text with a fixed number of decimals (the reports and the
// command line), and rounded to the precision of every float in the log and the summary.
#pragma once

#include <string>

namespace arena {

// `v` with `digits` decimals, as printf's "%.*f" writes it ("3.14", "-0.50").
std::string fixed(double v, int digits);
// The same with the sign always written ("+3.14", "-0.50", "+0.00").
std::string signed_fixed(double v, int digits);

// `v` rounded to 1e-6, with -0 written as 0: the precision of every float in the log.
double round_for_log(double v);

}  // namespace arena
