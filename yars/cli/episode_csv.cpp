#include "yars/cli/episode_csv.hpp"

namespace yars {

void write_csv_header(std::FILE* out, const RobotDescription& d, bool cart_pole) {
  std::fputs(cart_pole ? "step" : "step,t,x,y,z,roll,pitch,yaw", out);
  if (cart_pole)
    for (const auto& o : d.observables) std::fprintf(out, ",%s", o.name.c_str());
  for (const auto& s : d.sensors) std::fprintf(out, ",%s", s.name.c_str());
  for (const auto& m : d.motors) std::fprintf(out, ",%s", m.name.c_str());
  std::fputc('\n', out);
}

void write_csv_row(std::FILE* out, const Observation& obs, std::span<const double> commands, bool cart_pole) {
  std::fprintf(out, "%llu", static_cast<unsigned long long>(obs.step));
  if (cart_pole) {
    for (double v : obs.observables) std::fprintf(out, ",%.17g", v);
  } else {
    std::fprintf(out, ",%.17g", obs.t);
    for (int i = 0; i < kObservablePoseCount - 3; ++i) std::fprintf(out, ",%.17g", obs.observables[i]);  // x..yaw
  }
  for (double v : obs.sensors) std::fprintf(out, ",%.17g", v);
  for (double v : commands) std::fprintf(out, ",%.17g", v);
  std::fputc('\n', out);
}

}  // namespace yars
