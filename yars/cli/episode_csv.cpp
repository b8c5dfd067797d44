#include "yars/cli/episode_csv.hpp"

namespace yars {

void write_csv_header(std::FILE* out, const RobotDescription& d, bool cart_pole) {
  std::fputs(cart_pole ? "step,t" : "step,t,x,y,z,roll,pitch,yaw", out);
  if (cart_pole)
    for (const auto& o : d.observables)
      if (o.name != "t") std::fprintf(out, ",%s", o.name.c_str());
  for (const auto& s : d.sensors) std::fprintf(out, ",%s", s.name.c_str());
  for (const auto& m : d.motors) std::fprintf(out, ",%s", m.name.c_str());
  std::fputc('\n', out);
}

void write_csv_row(std::FILE* out, const Observation& obs, std::span<const double> commands, bool cart_pole) {
  std::fprintf(out, "%llu,%.17g", static_cast<unsigned long long>(obs.step), obs.t);
  if (cart_pole) {
    // Every observable but t (already the second column); t is the fourth from the end.
    for (std::size_t i = 0; i < obs.observables.size(); ++i)
      if (i + 3 != obs.observables.size()) std::fprintf(out, ",%.17g", obs.observables[i]);
  } else {
    for (int i = 0; i < kObservablePoseCount - 3; ++i) std::fprintf(out, ",%.17g", obs.observables[i]);  // x..yaw
  }
  for (double v : obs.sensors) std::fprintf(out, ",%.17g", v);
  for (double v : commands) std::fprintf(out, ",%.17g", v);
  std::fputc('\n', out);
}

}  // namespace yars
