// The table of exchange schemes (docs/coupling.md section 6).
#include "coupling/exchange/scheme.hpp"

namespace proppant::coupling::exchange {

namespace {
constexpr ExchangeSchemeInfo kSchemes[] = {
    {"pair", ExchangeScheme::Pair,
     "3D cosine bell per particle over its (2h)^3 cells, normalized over the particle's fluid cells"},
    {"separable", ExchangeScheme::Separable,
     "trilinear to the 8 nearest cells, then 1D cosine-bell passes per axis normalized along each line"},
};
}  // namespace

std::span<const ExchangeSchemeInfo> exchange_schemes() { return kSchemes; }

const ExchangeSchemeInfo* find_exchange_scheme(std::string_view name) {
  for (const auto& s : kSchemes)
    if (s.name == name) return &s;
  return nullptr;
}

std::string_view exchange_scheme_name(ExchangeScheme s) {
  for (const auto& i : kSchemes)
    if (i.scheme == s) return i.name;
  return "?";
}

}  // namespace proppant::coupling::exchange
