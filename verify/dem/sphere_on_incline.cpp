// Sphere on an incline: static, rolling, sliding (problem sphere_on_incline).
#include "verify/dem/common.hpp"

#include <cmath>
#include <string>

#include "verify/dem/verification.hpp"

namespace proppant::app::dem_problems {

using namespace dem;

std::vector<VerifyRecord> incline(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  struct Case { double deg; const char* regime; };
  for (Case c : {Case{0.3, "static"}, Case{10, "rolling"}, Case{25, "sliding"}}) {
    InclineResult res;
    const double w = time_call([&] { res = incline_run(c.deg, o.quick ? 0.02 : 0.05); });
    const std::string s = format_value("theta=%.3g deg ", c.deg) + c.regime;
    if (std::string(c.regime) == "static") {
      out.push_back(rec("sphere_on_incline", s, "a/(g sin)", std::abs(res.accel) / res.g_sin, 0.02, w));
    } else {
      out.push_back(rec("sphere_on_incline", s + format_value(" a=%.4g", res.accel) + format_value(" pred=%.4g", res.accel_pred),
                        "accel_rel_err", std::abs(res.accel / res.accel_pred - 1), 0.01, w));
      out.push_back(rec("sphere_on_incline", s + format_value(" pred=%.4g", res.spin_accel_pred), "spin_accel_rel_err",
                        std::abs(res.spin_accel / res.spin_accel_pred - 1), 0.01, w));
    }
  }
  return out;
}

}  // namespace proppant::app::dem_problems
