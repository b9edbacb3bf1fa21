#pragma once
// The coupled verification problems that have a file of their own in verify/coupled/
// (registered in problems.cpp).
#include <vector>

#include "verify/report.hpp"

namespace proppant::app::coupled_problems {

std::vector<VerifyRecord> hindered_settling(const VerifyOptions& o);   // hindered_settling.cpp
std::vector<VerifyRecord> fluidization(const VerifyOptions& o);        // fluidization.cpp
// Garside & Al-Dibouni (1977) Richardson-Zaki exponent at the terminal Reynolds number.
double richardson_zaki_exponent(double re_t);

}  // namespace proppant::app::coupled_problems
