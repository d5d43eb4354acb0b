// Prints what a driver feels of Starling's vehicle model (env/vehicle.hpp, measure_drive_feel), for
// the default VehicleDef and with the tyre-friction limit at MetaDrive's wheel_friction 0.9, as the
// Markdown rows of the table in docs/observation.md, "Vehicle dynamics compared with MetaDrive".
//   cmake --build build --target drive_feel && build/bench/drive_feel
#include "env/vehicle.hpp"

#include <cstdio>

int main() {
  using namespace starling;
  const VehicleDef kinematic;
  VehicleDef friction;
  friction.friction_mu = 0.9;
  const DriveFeel a = measure_drive_feel(kinematic), b = measure_drive_feel(friction);
  std::printf("| figure | Starling default | Starling, friction-mu = 0.9 |\n|---|---|---|\n");
  std::printf("| top speed at full throttle | %.2f m/s (%.1f km/h) | %.2f m/s (%.1f km/h) |\n", a.top_speed_mps,
              a.top_speed_mps * 3.6, b.top_speed_mps, b.top_speed_mps * 3.6);
  std::printf("| 0 -> 50 km/h at full throttle | %.2f s | %.2f s |\n", a.zero_to_50_s, b.zero_to_50_s);
  std::printf("| stopping distance from 50 km/h at full brake | %.2f m | %.2f m |\n", a.stop_from_50_m, b.stop_from_50_m);
  std::printf("| tightest turn radius at 20 km/h (footprint centre) | %.2f m | %.2f m |\n", a.turn_radius_20_m, b.turn_radius_20_m);
  std::printf("| tightest turn radius at 40 km/h (footprint centre) | %.2f m | %.2f m |\n", a.turn_radius_40_m, b.turn_radius_40_m);
  return 0;
}
