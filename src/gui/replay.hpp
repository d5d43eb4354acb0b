// gui: replaying recorded trajectories in a separate sumo-gui process, the only code in Starling
// that includes libtraci (the TraCI client library; src/sim stays the only libsumo code). It
// starts sumo-gui on a scenario's net (under xvfb-run when rendering headless), places every
// recorded car each step with moveToXY, colours the attack target, its neighbours and the
// target's neighbourhood ring (a red disc on attacked steps), follows the target, and writes a PNG
// screenshot per frame; encode_video() assembles frames with ffmpeg. It decides nothing about
// the episode: it shows what the trajectories table holds.
#pragma once

#include "core/records.hpp"

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace starling::gui {

struct Rgb {
  int r = 0, g = 0, b = 0;
};
// The palette of a replay (docs/replay in README): fixed, so pictures can be checked by colour.
inline constexpr Rgb kTargetColour{255, 0, 255};     // the attack target: magenta
inline constexpr Rgb kNeighbourColour{255, 200, 0};  // cars within the radius of the target: amber
inline constexpr Rgb kCarColour{70, 150, 255};       // every other car: blue
inline constexpr Rgb kDiscColour{255, 0, 255};       // the ring of the target's neighbourhood
inline constexpr Rgb kAttackedDiscColour{255, 0, 0}; // the disc, filled, on a step the target was attacked

struct ReplayDef {
  std::filesystem::path net_file;       // the scenario's own net
  std::filesystem::path snapshots_dir;  // empty: show on $DISPLAY; else frame_00000.png ... here, headless
  std::string sumo_gui = "sumo-gui";    // the sumo-gui executable (PATH lookup)
  int width = 1280, height = 800;       // window and frame size in pixels
  double zoom_percent = 300;            // sumo-gui zoom (100 = the whole net)
  int delay_ms = 100;                   // on a display: sumo-gui's delay per step
  int every = 1;                        // a frame every this many recorded steps
  double radius_m = 10;                 // radius of the neighbourhood disc and of the neighbour colour
  double car_length_m = 4.51, car_width_m = 1.852;  // footprint drawn (the env's VehicleDef)
  bool follow_target = true;            // centre the view on the target while it drives
};

struct ReplayResult {
  int frames = 0;           // frames shown (and written, with snapshots)
  int attacked_frames = 0;  // frames of a step on which the target was attacked
  std::vector<std::filesystem::path> files;  // the PNG frames, in order
};

// Plays rows (one env episode's trajectories, ordered by step then agent) in sumo-gui. progress
// (may be empty) is called after each frame with (frame, total frames). Throws InputError when
// sumo-gui (or xvfb-run, for snapshots) cannot be started, SimulationError when TraCI fails.
ReplayResult replay(const ReplayDef& def, std::span<const TrajectoryRecord> rows,
                    const std::function<void(int, int)>& progress = {});

// Assembles frame_%05d.png of dir into an H.264 MP4 at fps with ffmpeg (InputError when ffmpeg
// is missing or fails, with its message).
void encode_video(const std::filesystem::path& dir, int fps, const std::filesystem::path& file);

// The first executable named `name` on PATH (or name itself when it holds a '/' and exists);
// empty when none.
std::string find_executable(const std::string& name);

}  // namespace starling::gui
