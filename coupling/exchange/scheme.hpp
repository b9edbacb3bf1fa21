#pragma once
// The selectable exchange schemes (docs/coupling.md section 6): how particle volume and
// reactions reach the cells and how the fluid is read at the particles. Both use the cosine
// bell of exchange/kernel.hpp with the same half-width; the case loader, setup, verify and
// --help read this one table.
#include <span>
#include <string>
#include <string_view>

namespace proppant::coupling::exchange {

enum class ExchangeScheme {
  Pair,       // per particle-cell pair: 3D bell at the particle, normalized per particle
  Separable,  // trilinear to the 8 nearest cells, then three 1D bell passes normalized per line
};

struct ExchangeSchemeInfo {
  std::string_view name;     // as written in a case file: [coupling] exchange = "..."
  ExchangeScheme scheme;
  std::string_view summary;  // one line for --help and check
};

std::span<const ExchangeSchemeInfo> exchange_schemes();
// nullptr if no scheme has that name.
const ExchangeSchemeInfo* find_exchange_scheme(std::string_view name);
std::string_view exchange_scheme_name(ExchangeScheme s);

}  // namespace proppant::coupling::exchange
