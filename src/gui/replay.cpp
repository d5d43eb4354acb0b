// gui: the sumo-gui replay client (libtraci) and the ffmpeg frame encoder.
#include "gui/replay.hpp"

#include "core/errors.hpp"
#include "sim/sumo_bridge.hpp"  // sumo_angle_from_heading only (no libsumo header)

#include <libsumo/libtraci.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

extern char** environ;

namespace starling::gui {
namespace {

constexpr const char* kView = "View #0";
constexpr const char* kDisc = "starling_target_neighbourhood";
constexpr const char* kRoute = "starling_replay";
constexpr int kDiscLayer = 100;  // above the roads, below the vehicles
constexpr int kSettleSteps = 2;  // steps sumo-gui gets before the first frame

libsumo::TraCIColor colour(const Rgb& c, int alpha = 255) { return libsumo::TraCIColor(c.r, c.g, c.b, alpha); }

// A TCP port free on the loopback interface right now (the kernel's pick).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw SimulationError(std::string("replay: cannot open a socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(fd);
    throw SimulationError(std::string("replay: cannot find a free port: ") + std::strerror(errno));
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

// Starts argv[0] (PATH lookup) with argv; stdout and stderr go to log_file when given. Its stdin
// is /dev/null: ffmpeg and xvfb-run read their stdin, which would swallow the input of a script
// that runs `starling replay` (a shell loop's next lines).
pid_t spawn(const std::vector<std::string>& argv, const std::string& log_file) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (!log_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw InputError("cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string tail_of(const std::string& file) {
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) return "";
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  if (text.size() > 800) text = text.substr(text.size() - 800);
  return text;
}

libsumo::TraCIPositionVector circle(double x, double y, double r) {
  libsumo::TraCIPositionVector shape;
  constexpr int kPoints = 36;
  for (int k = 0; k < kPoints; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / kPoints;
    libsumo::TraCIPosition p;
    p.x = x + r * std::cos(a);
    p.y = y + r * std::sin(a);
    shape.value.push_back(p);
  }
  return shape;
}

std::string vehicle_id(std::int64_t agent_id) { return "agent" + std::to_string(agent_id); }

}  // namespace

std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

ReplayResult replay(const ReplayDef& def, std::span<const TrajectoryRecord> rows,
                    const std::function<void(int, int)>& progress) {
  if (rows.empty()) throw InputError("replay: no trajectory rows to play");
  const bool headless = !def.snapshots_dir.empty();
  if (find_executable(def.sumo_gui).empty()) {
    throw InputError("replay: '" + def.sumo_gui + "' not found; install Debian's sumo package (it ships sumo-gui)");
  }
  if (headless && find_executable("xvfb-run").empty()) {
    throw InputError("replay: --snapshots renders under Xvfb, but xvfb-run is not installed; install Debian's xvfb package");
  }
  if (!headless && std::getenv("DISPLAY") == nullptr) {
    throw InputError("replay: no X display ($DISPLAY is unset); pass --snapshots DIR (or --video FILE.mp4) to render "
                     "headless under Xvfb");
  }
  // The steps, and the frames among them.
  std::map<int, std::vector<const TrajectoryRecord*>> by_step;
  for (const TrajectoryRecord& r : rows) by_step[r.step].push_back(&r);
  std::vector<int> frame_steps;
  int k = 0;
  for (const auto& [step, cars] : by_step) {
    if (k++ % std::max(1, def.every) == 0) frame_steps.push_back(step);
  }

  const int port = free_port();
  const std::string size = std::to_string(def.width) + "," + std::to_string(def.height);
  std::vector<std::string> argv;
  if (headless) {
    argv = {"xvfb-run", "-a", "-s",
            "-screen 0 " + std::to_string(def.width + 64) + "x" + std::to_string(def.height + 256) + "x24"};
  }
  for (const std::string& a : {def.sumo_gui, std::string("--net-file"), def.net_file.string(), std::string("--start"),
                               std::string("--quit-on-end"), std::string("--window-size"), size,
                               std::string("--window-pos"), std::string("0,0"), std::string("--step-length"),
                               std::string("0.1"), std::string("--no-step-log"), std::string("--no-warnings"),
                               std::string("--delay"), std::to_string(headless ? 0 : def.delay_ms),
                               std::string("--remote-port"), std::to_string(port)}) {
    argv.push_back(a);
  }
  const std::string log = (std::filesystem::temp_directory_path() / ("starling_replay_" + std::to_string(port) + ".log")).string();
  const pid_t pid = spawn(argv, log);
  ReplayResult result;
  try {
    // libtraci reports every refused attempt on std::cout/cerr while sumo-gui starts up: silenced.
    std::ostringstream sink;
    auto* out = std::cout.rdbuf(sink.rdbuf());
    auto* err = std::cerr.rdbuf(sink.rdbuf());
    try {
      libtraci::Simulation::init(port, 120, "localhost");
    } catch (...) {
      std::cout.rdbuf(out);
      std::cerr.rdbuf(err);
      throw;
    }
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
  } catch (const std::exception& e) {
    ::kill(pid, SIGTERM);
    wait_exit(pid);
    throw InputError("replay: sumo-gui did not accept a TraCI connection on port " + std::to_string(port) + " (" +
                     e.what() + "); its output:\n" + tail_of(log));
  }
  try {
    std::string first_edge;
    for (const std::string& e : libtraci::Edge::getIDList()) {
      if (!e.empty() && e[0] != ':') {
        first_edge = e;
        break;
      }
    }
    libtraci::Route::add(kRoute, {first_edge});
    libtraci::VehicleType::setLength("DEFAULT_VEHTYPE", def.car_length_m);
    libtraci::VehicleType::setWidth("DEFAULT_VEHTYPE", def.car_width_m);
    libtraci::VehicleType::setShapeClass("DEFAULT_VEHTYPE", "passenger");
    libtraci::GUI::setSchema(kView, "real world");
    libtraci::GUI::setZoom(kView, def.zoom_percent);
    const std::filesystem::path settle_file = def.snapshots_dir / "settle.png";
    bool disc_shown = false;
    std::set<std::string> present;
    const int total = static_cast<int>(frame_steps.size());
    // Frame 0 is shown twice: sumo-gui lays its window out and applies the first zoom and offset
    // only over its first steps, so the first pass (settle) writes no picture.
    for (int pass = 0; pass <= total; ++pass) {
      const bool settle = pass == 0;
      const int f = settle ? 0 : pass - 1;
      const auto& cars = by_step.at(frame_steps[static_cast<std::size_t>(f)]);
      const TrajectoryRecord* target = nullptr;
      for (const TrajectoryRecord* c : cars) {
        if (c->is_target && (!target || c->attacked)) target = c;
      }
      std::set<std::string> now;
      for (const TrajectoryRecord* c : cars) {
        const std::string id = vehicle_id(c->agent_id);
        now.insert(id);
        const double fx = c->x_m + 0.5 * def.car_length_m * std::cos(c->heading_rad);
        const double fy = c->y_m + 0.5 * def.car_length_m * std::sin(c->heading_rad);
        const double angle = sumo_angle_from_heading(c->heading_rad);
        auto place = [&] { libtraci::Vehicle::moveToXY(id, "", -1, fx, fy, angle, 2); };
        if (!present.count(id)) libtraci::Vehicle::add(id, kRoute, "DEFAULT_VEHTYPE", "now");
        try {
          place();
        } catch (const libsumo::TraCIException&) {
          libtraci::Vehicle::add(id, kRoute, "DEFAULT_VEHTYPE", "now");  // sumo-gui let it arrive: put it back
          place();
        }
        libtraci::Vehicle::setSpeed(id, c->speed_mps);
        Rgb col = kCarColour;
        if (c == target || c->is_target) {
          col = kTargetColour;
        } else if (target && std::hypot(c->x_m - target->x_m, c->y_m - target->y_m) < def.radius_m) {
          col = kNeighbourColour;
        }
        libtraci::Vehicle::setColor(id, colour(col));
      }
      for (const std::string& id : present) {
        if (now.count(id)) continue;
        try {
          libtraci::Vehicle::remove(id);
        } catch (const libsumo::TraCIException&) {
          // already gone
        }
      }
      present = std::move(now);
      if (target) {
        const auto shape = circle(target->x_m, target->y_m, def.radius_m);
        // A ring around the target; filled red on an attacked step.
        const auto disc = target->attacked ? colour(kAttackedDiscColour, 140) : colour(kDiscColour);
        if (!disc_shown) {
          libtraci::Polygon::add(kDisc, shape, disc, target->attacked, "", kDiscLayer, 0.4);
          disc_shown = true;
        } else {
          libtraci::Polygon::setShape(kDisc, shape);
          libtraci::Polygon::setColor(kDisc, disc);
          libtraci::Polygon::setFilled(kDisc, target->attacked);
        }
        if (target->attacked && !settle) ++result.attacked_frames;
        if (def.follow_target) libtraci::GUI::setOffset(kView, target->x_m, target->y_m);
      } else if (disc_shown) {
        libtraci::Polygon::remove(kDisc);
        disc_shown = false;
      }
      if (headless && settle) {
        // sumo-gui's first sized screenshot comes out with a stale viewport: taken and dropped.
        libtraci::GUI::screenshot(kView, std::filesystem::absolute(settle_file).string(), def.width, def.height);
      }
      if (headless && !settle) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", f);
        const std::filesystem::path file = def.snapshots_dir / name;
        libtraci::GUI::screenshot(kView, std::filesystem::absolute(file).string(), def.width, def.height);
        result.files.push_back(file);
      }
      libtraci::Simulation::step();
      if (settle) {
        for (int settled = 0; settled < kSettleSteps; ++settled) libtraci::Simulation::step();
        continue;
      }
      ++result.frames;
      if (progress) progress(f + 1, total);
    }
    libtraci::Simulation::step();  // the last screenshot is written during a step
    libtraci::Simulation::close();
  } catch (const std::exception& e) {
    try {
      libtraci::Simulation::close();
    } catch (...) {
    }
    ::kill(pid, SIGTERM);
    wait_exit(pid);
    throw SimulationError(std::string("replay: sumo-gui failed: ") + e.what() + "\n" + tail_of(log));
  }
  wait_exit(pid);
  std::filesystem::remove(log);
  if (headless) std::filesystem::remove(def.snapshots_dir / "settle.png");
  for (const auto& file : result.files) {
    if (!std::filesystem::exists(file)) {
      throw SimulationError("replay: sumo-gui did not write " + file.string());
    }
  }
  return result;
}

void encode_video(const std::filesystem::path& dir, int fps, const std::filesystem::path& file) {
  if (find_executable("ffmpeg").empty()) {
    throw InputError("--video needs ffmpeg, which is not installed; install Debian's ffmpeg package");
  }
  const std::string log = (std::filesystem::temp_directory_path() / ("starling_ffmpeg_" + std::to_string(::getpid()) + ".log")).string();
  const pid_t pid = spawn({"ffmpeg", "-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-i",
                           (dir / "frame_%05d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264",
                           "-pix_fmt", "yuv420p", file.string()},
                          log);
  const int rc = wait_exit(pid);
  const std::string out = tail_of(log);
  std::filesystem::remove(log);
  if (rc != 0) throw InputError("ffmpeg could not make " + file.string() + " (exit " + std::to_string(rc) + "): " + out);
}

}  // namespace starling::gui
