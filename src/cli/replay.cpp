// cli: `starling replay`, one recorded env episode (the trajectories table) played in sumo-gui on
// the scenario's own net, on the display or headless into PNG frames and an MP4 video.
#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/world.hpp"
#include "core/errors.hpp"
#include "env/vehicle.hpp"
#include "gui/replay.hpp"
#include "scenario/scenario.hpp"
#include "store/report_queries.hpp"
#include "store/run_store.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace starling::cli {
namespace {

// The value of `key = value` in INI text; "" when absent.
std::string ini_value(const std::string& ini, const std::string& key) {
  std::istringstream in(ini);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + " = ", 0) == 0) return line.substr(key.size() + 3);
  }
  return "";
}

// A fresh temporary directory for frames that only feed the video.
std::filesystem::path temp_frames_dir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "starling_frames_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw InputError("cannot create a temporary directory for the video's frames");
  return tmpl;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  return guarded("replay", [&]() -> int {
    std::string db_path = kDefaultDb, scenario_dir, snapshots, video, sumo_gui = "sumo-gui";
    std::int64_t run_id = 0;
    int episode = 0, fps = 10, steps = 0, start_step = 1;
    bool no_follow = false;
    gui::ReplayDef def;
    po::options_description desc("Options (each can also be set as `name = value` in the --config INI file)");
    desc.add_options()
        ("help,h", "show this help")
        ("config", po::value<std::string>(), "INI file of settings; flags on the command line win over it")
        ("db", from_def(&db_path), "SQLite run store holding the run (recorded with --record-trajectories; the same default "
         "for every command)")
        ("run", po::value(&run_id)->required(), "run_id of the eval or simulate run to replay")
        ("episode", po::value(&episode), "env episode of the run to replay (its env_episode number; default: the run's "
         "first recorded one; `starling runs --db FILE --run R` lists them)")
        ("scenario", po::value(&scenario_dir), "scenario folder (default: the run's own --scenario, from runs.config_ini); "
         "its manifest's name must be the run's scenario")
        ("snapshots", po::value(&snapshots), "write one PNG frame per shown step into this folder (created if missing), "
         "rendering headless: sumo-gui runs under xvfb-run (Debian's xvfb)")
        ("video", po::value(&video), "assemble the frames into this H.264 .mp4 with ffmpeg (Debian's ffmpeg); headless; "
         "without --snapshots the frames go to a temporary folder")
        ("fps", from_def(&fps), "video frames per second (10 = real time at every step)")
        ("every", from_def(&def.every), "show every N-th recorded step")
        ("start-step", from_def(&start_step), "first env step to show (trajectories.step, 1 = the first)")
        ("steps", from_def(&steps), "replay only N recorded steps from the start step (0 = all)")
        ("zoom", from_def(&def.zoom_percent), "sumo-gui zoom in percent (100 = the whole net)")
        ("width", from_def(&def.width), "window and frame width in pixels")
        ("height", from_def(&def.height), "window and frame height in pixels")
        ("delay", from_def(&def.delay_ms), "on a display: milliseconds per step (sumo-gui's --delay)")
        ("no-follow", po::bool_switch(&no_follow), "keep the view still instead of centring it on the target")
        ("sumo-gui", from_def(&sumo_gui), "the sumo-gui executable");
    po::variables_map vm;
    const std::string usage =
        "usage: starling replay [--db FILE] --run R [--episode E] [--snapshots DIR] [--video FILE.mp4]\n\n"
        "Plays env episode E (default: the run's first recorded one) of run R, recorded by `starling eval|simulate\n"
        "--record-trajectories`, in sumo-gui on the scenario's own net: the attack target magenta, cars within its\n"
        "neighbourhood radius amber, the others blue; a magenta ring of that radius around the target, a red disc on\n"
        "the steps it was attacked; the view follows the target. Without --snapshots or --video it shows on $DISPLAY.";
    if (!parse_with_config("replay", usage, args, desc, nullptr, vm)) return 0;
    if (episode < 0) throw InputError("--episode must be >= 0, got " + std::to_string(episode));
    if (fps < 1 || fps > 120) throw InputError("--fps must be in 1..120, got " + std::to_string(fps));
    if (def.every < 1) throw InputError("--every must be at least 1, got " + std::to_string(def.every));
    if (steps < 0) throw InputError("--steps must be >= 0 (0 = all), got " + std::to_string(steps));
    if (!(def.zoom_percent > 0 && def.zoom_percent <= 1e6)) throw InputError("--zoom must be a percentage > 0");
    if (def.width < 64 || def.width > 7680 || def.height < 64 || def.height > 4320) {
      throw InputError("--width and --height must be in 64..7680 and 64..4320 pixels");
    }
    if (def.delay_ms < 0) throw InputError("--delay must be >= 0 ms, got " + std::to_string(def.delay_ms));
    if (!video.empty() && std::filesystem::path(video).extension() != ".mp4") {
      throw InputError("--video must name an .mp4 file, got '" + video + "'");
    }
    if (!video.empty() && gui::find_executable("ffmpeg").empty()) {
      throw InputError("--video needs ffmpeg, which is not installed; install Debian's ffmpeg package");
    }
    if (!video.empty()) {
      const auto dir = std::filesystem::path(video).parent_path();
      if (!dir.empty() && !std::filesystem::is_directory(dir)) {
        throw InputError("--video directory '" + dir.string() + "' does not exist; create it or pick another path");
      }
    }
    // Read-only, as `report` and `runs` read it (an archived store on a read-only mount included).
    ReportReader store(db_path);
    const std::optional<StoredRun> run = store.find_run(run_id);
    if (!run) throw InputError("--run " + std::to_string(run_id) + ": " + db_path + " holds no such run");
    // The env episodes the run recorded, for the default and for the message when E is not one.
    std::vector<std::int64_t> recorded;
    for (const EpisodeListing& e : store.episodes(run_id)) {
      if (e.trajectories) recorded.push_back(e.env_episode);
    }
    if (recorded.empty()) {
      throw InputError("run " + std::to_string(run_id) + " (" + run->command + ") recorded no trajectories; record them with "
                       "`starling eval|simulate --record-trajectories` (train runs never do)");
    }
    if (!vm.count("episode")) episode = static_cast<int>(recorded.front());
    std::vector<TrajectoryRecord> rows = store.trajectory(run_id, episode);
    if (rows.empty()) {
      std::string list;
      for (std::size_t i = 0; i < recorded.size() && i < 10; ++i) list += (i ? ", " : "") + std::to_string(recorded[i]);
      if (recorded.size() > 10) list += ", ... (" + std::to_string(recorded.size()) + " in all)";
      throw InputError("run " + std::to_string(run_id) + " recorded no trajectories for env episode " + std::to_string(episode) +
                       "; it recorded env episodes " + list + " (pass one as --episode, or leave --episode out for the first)");
    }
    std::erase_if(rows, [&](const TrajectoryRecord& r) { return r.step < start_step; });
    if (rows.empty()) {
      throw InputError("--start-step " + std::to_string(start_step) + " is past the last recorded step of env episode " +
                       std::to_string(episode));
    }
    if (steps > 0) {
      const int last = rows.front().step + steps - 1;
      std::erase_if(rows, [&](const TrajectoryRecord& r) { return r.step > last; });
    }
    if (scenario_dir.empty()) scenario_dir = ini_value(run->config_ini, "scenario");
    if (scenario_dir.empty() || !std::filesystem::is_directory(scenario_dir)) {
      throw InputError("the run's scenario folder '" + scenario_dir + "' is not here; pass --scenario DIR (a folder of " +
                       run->scenario + ")");
    }
    const ManifestDef manifest = read_manifest(scenario_dir);
    if (manifest.name != run->scenario) {
      throw InputError("--scenario " + scenario_dir + " is '" + manifest.name + "', but run " + std::to_string(run_id) +
                       " drove '" + run->scenario + "'");
    }
    def.net_file = manifest.net_file;
    // The recording's positions are on the net the run drove: another net would draw them wrong.
    if (!run->net_hash.empty() && net_file_hash(manifest.net_file) != run->net_hash) {
      throw InputError("the net " + manifest.net_file.string() + " is not the one run " + std::to_string(run_id) +
                       " drove (net hash " + run->net_hash + ", this file's " + net_file_hash(manifest.net_file) +
                       "); replay it on the scenario as it was recorded (restore the net, or pass --scenario with it)");
    }
    def.sumo_gui = sumo_gui;
    def.follow_target = !no_follow;
    const VehicleDef vehicle;
    def.car_length_m = vehicle.length_m;
    def.car_width_m = vehicle.width_m;
    const std::string radius = ini_value(run->config_ini, run->attack == "none" ? "neighbour-radius" : "attack-radius");
    if (!radius.empty()) def.radius_m = std::stod(radius);
    std::filesystem::path frames_dir;
    bool temp_frames = false;
    if (!snapshots.empty()) {
      frames_dir = snapshots;
      std::filesystem::create_directories(frames_dir);
    } else if (!video.empty()) {
      frames_dir = temp_frames_dir();
      temp_frames = true;
    }
    def.snapshots_dir = frames_dir;
    const bool tty = isatty(STDERR_FILENO);
    gui::ReplayResult result;
    try {
      result = gui::replay(def, rows, [&](int frame, int total) {
        if (frame % 50 == 0 || frame == total) {
          std::cerr << (tty ? "\r" : "") << "frame " << frame << "/" << total << (tty ? "\033[K" : "\n") << std::flush;
        }
      });
      if (tty) std::cerr << "\n";
      if (!video.empty()) gui::encode_video(frames_dir, fps, video);
    } catch (...) {
      if (temp_frames) std::filesystem::remove_all(frames_dir);
      throw;
    }
    if (temp_frames) std::filesystem::remove_all(frames_dir);
    std::cout << "replayed run " << run_id << " (" << run->command << (run->algorithm.empty() ? "" : " of " + run->algorithm)
              << " on " << run->scenario << ", attack " << run->attack << ") env episode " << episode << ": "
              << result.frames << " frames, " << result.attacked_frames << " with the target attacked";
    if (!snapshots.empty()) std::cout << "; frames in " << snapshots;
    if (!video.empty()) std::cout << "; video " << video;
    std::cout << "\n";
    return 0;
  });
}

}  // namespace starling::cli
