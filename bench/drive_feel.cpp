// Prints what a driver feels of Starling's vehicle model (env/vehicle.hpp, measure_drive_feel), for
// the default VehicleDef, with the tyre-friction limit at MetaDrive's wheel_friction 0.9, and with
// the first model's linear 6 m/s^2 brake and no coast-down, as the Markdown rows of the table in docs/observation.md, "Vehicle dynamics compared with MetaDrive".
//   cmake --build build --target drive_feel && build/bench/drive_feel
#include "env/vehicle.hpp"

#include <cstdio>

int main() {
  using namespace starling;
  const VehicleDef kinematic;
  VehicleDef friction;
  friction.friction_mu = 0.9;
  VehicleDef linear;
  linear.max_brake_mps2 = 6.0;
  linear.brake_knee = 1.0;
  linear.coast_decel_mps2 = 0.0;
  const DriveFeel f[3] = {measure_drive_feel(kinematic), measure_drive_feel(friction), measure_drive_feel(linear)};
  std::printf("| figure | Starling default | Starling, friction-mu = 0.9 | Starling, linear 6 m/s^2 brake, no coast |\n"
              "|---|---|---|---|\n");
  const auto row = [&](const char* name, const char* fmt, auto field, double scale = 0.0) {
    std::printf("| %s |", name);
    for (const DriveFeel& d : f) {
      std::printf(" ");
      std::printf(fmt, d.*field);
      if (scale > 0) std::printf(" (%.1f km/h)", d.*field * scale);
      std::printf(" |");
    }
    std::printf("\n");
  };
  row("top speed at full throttle", "%.2f m/s", &DriveFeel::top_speed_mps, 3.6);
  row("0 -> 50 km/h at full throttle", "%.2f s", &DriveFeel::zero_to_50_s);
  row("stopping distance from 50 km/h at full brake", "%.2f m", &DriveFeel::stop_from_50_m);
  row("stopping distance from 50 km/h at half brake (a1 = -0.5)", "%.2f m", &DriveFeel::stop_from_50_half_m);
  row("speed after 10 s at a1 = 0 from 50 km/h", "%.2f m/s", &DriveFeel::coast_10s_from_50_mps, 3.6);
  row("tightest turn radius at 20 km/h (footprint centre)", "%.2f m", &DriveFeel::turn_radius_20_m);
  row("tightest turn radius at 40 km/h (footprint centre)", "%.2f m", &DriveFeel::turn_radius_40_m);
  return 0;
}
