#include "coupling/monitors/dune_profile.hpp"

namespace proppant::monitors {

DuneProfile dune_profile(const Segment& seg, const std::vector<double>& tops) {
  DuneProfile p;
  p.s.resize(seg.ns);
  p.h.assign(seg.ns, 0.0);
  for (int is = 0; is < seg.ns; ++is) {
    p.s[is] = seg.s_of_bin(is);
    double sum = 0;
    for (int iw = 0; iw < seg.nw; ++iw) sum += tops[is + seg.ns * iw];
    p.h[is] = sum / seg.nw;
    if (p.h[is] > p.h_max) {
      p.h_max = p.h[is];
      p.s_max = p.s[is];
    }
  }
  return p;
}

}  // namespace proppant::monitors
