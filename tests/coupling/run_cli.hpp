#pragma once
// Runs the proppant executable with arguments; returns its exit code and combined output.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <sys/wait.h>

struct CliResult {
  int code;
  std::string out;
};

inline CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(PROPPANT_BINARY) + " " + args + " 2>&1";
  CliResult r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The momentum line `proppant run` prints at the end of a coupled run: the exchange to the
// particles and the sum with the exchange to the fluid (docs/robustness.md "Conservation").
// Checks that the sum is round-off against the exchange (relative `tol`) and that there was one.
inline void check_momentum_balance(const std::string& out, double tol = 1e-12) {
  const auto l = out.find("\nmomentum ");
  REQUIRE(l != std::string::npos);
  double p[3], s[3];
  const auto a = out.find("to particles (", l), b = out.find("sum (", l);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  REQUIRE(std::sscanf(out.c_str() + a + 14, "%lf, %lf, %lf", &p[0], &p[1], &p[2]) == 3);
  REQUIRE(std::sscanf(out.c_str() + b + 5, "%lf, %lf, %lf", &s[0], &s[1], &s[2]) == 3);
  const double scale = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  CHECK(scale > 0);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(s[k]) <= tol * scale);
}
