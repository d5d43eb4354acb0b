// report: report.md, CSVs, gnuplot plots and report.html, written atomically; see output.hpp.
#include "report/output.hpp"

#include "core/errors.hpp"
#include "core/interrupt.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <map>
#include <sstream>

namespace starling::report {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw SimulationError("report: cannot write " + file.string());
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Markdown cell text: '|' would split the cell.
std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string csv_text(const Table& t) {
  std::string out;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (i) out += ',';
    out += t.columns[i];
  }
  out += "\n";
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += csv_cell(row[i]);
    }
    out += "\n";
  }
  return out;
}

// A table as the page shows it: a value column followed by its two interval columns
// (<x>ci95_low, <x>ci95_high) becomes one column, "value [low, high]" (the value alone when the
// interval is one point or absent), so the wide tables fit a page; the CSV keeps every column.
struct Shown {
  std::vector<std::string> columns;
  std::vector<bool> text;  // per column: left-aligned text (not a number)
  std::vector<std::vector<std::string>> rows;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Shown shown(const Table& t) {
  Shown out;
  std::vector<std::pair<std::size_t, bool>> groups;  // first column, merged with the next two
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const bool merged = i + 2 < t.columns.size() && ends_with(t.columns[i + 1], "ci95_low") &&
                        ends_with(t.columns[i + 2], "ci95_high");
    groups.emplace_back(i, merged);
    out.columns.push_back(merged ? t.columns[i] + " [95% CI]" : t.columns[i]);
    if (merged) i += 2;
  }
  out.text.assign(groups.size(), true);
  for (const auto& row : t.rows) {
    std::vector<std::string> cells;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto [i, merged] = groups[g];
      const Cell& v = row[i];
      if (!std::holds_alternative<std::string>(v) && !std::holds_alternative<std::monostate>(v)) out.text[g] = false;
      std::string cell = display_cell(v);
      if (merged && !std::holds_alternative<std::monostate>(v)) {
        const std::string lo = display_cell(row[i + 1]), hi = display_cell(row[i + 2]);
        if (!lo.empty() && !hi.empty() && lo != hi) cell += " [" + lo + ", " + hi + "]";
      }
      cells.push_back(std::move(cell));
    }
    out.rows.push_back(std::move(cells));
  }
  return out;
}

const char* const kCurvesText =
    "Success rate per training iteration (iterations table: every agent that ended in the iteration, target cars "
    "included) against env steps; one line per attack in its fixed colour (benign blue, anti-correlated red), the "
    "mean over seeds with its 95% bootstrap band where a line has two seeds or more.";
const char* const kForestText =
    "Each attacked cell's victims: Starling's attack-minus-benign difference paired by seed (point, 95% bootstrap "
    "interval) and the study's difference (open square) where it has the cell.";

const char* const kDoseText =
    "Each attacked cell (victim algorithm x attack label) at the poisoned share of all its transitions (log scale) "
    "against its victims' success difference to benign at the end of training, paired by seed, with its 95% bootstrap "
    "interval; one colour per victim algorithm (`dose_train.csv`).";

const char* const kRocText =
    "Step level, per scenario and algorithm (or driver): one curve per attack and detector, every scored step of the "
    "group's runs pooled; a step is flagged when its score is at or above the threshold, the true positive rate is the "
    "share of the attacked steps flagged, the false positive rate the share of the other steps (roc_steps.csv; the "
    "legend gives each curve's AUC). Solid: the neighbour-consistency monitor; dashed: the action-consistency check.";

void markdown_table(std::ostringstream& md, const Table& t) {
  md << "\n## " << t.title << (t.csv ? " (`" + t.name + ".csv`)" : std::string()) << "\n\n";
  if (!t.note.empty()) md << t.note << "\n\n";
  if (t.rows.empty()) {
    md << "(none)\n";
    return;
  }
  const Shown v = shown(t);
  md << "|";
  for (const auto& c : v.columns) md << " " << md_escape(c) << " |";
  md << "\n|";
  for (std::size_t i = 0; i < v.columns.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : v.rows) {
    md << "|";
    for (const std::string& c : row) md << " " << md_escape(c) << " |";
    md << "\n";
  }
}

// The report's order, in both documents: the headline (the study's question answered), the
// figures (forest plots, then learning curves), exposure, then the details.
// A figure group: each drawn plot's stem and its SVG text.
using Figures = std::vector<std::pair<std::string, std::string>>;

std::string markdown(const Report& r, const Figures& forest_files, const Figures& curve_files, const Figures& dose_files,
                     const Figures& roc_files) {
  std::ostringstream md;
  md << "# Starling report\n\nRun store: `" << r.db << "`\n\n";
  for (const auto& line : r.header) md << "- " << line << "\n";
  md << "\nEvery table but the headline is also a CSV file of the same name in this folder (exact values; here "
        "rounded to 3 decimals, a value and its 95% interval in one column); the headline shows columns of "
        "`verdicts_*.csv`. Method: docs/report.md.\n";
  for (const Table& t : r.tables) {
    if (t.in_markdown && t.section == Section::headline) markdown_table(md, t);
  }
  if (!forest_files.empty()) {
    md << "\n## Paired differences, attack minus benign (forest plots)\n\n" << kForestText << "\n\n";
    for (const auto& [f, svg] : forest_files) md << "![" << f << "](plots/" << f << ".svg)\n\n";
  }
  if (!dose_files.empty()) {
    md << "\n## Effect against dose\n\n" << kDoseText << "\n\n";
    for (const auto& [f, svg] : dose_files) md << "![" << f << "](plots/" << f << ".svg)\n\n";
  }
  if (!curve_files.empty()) {
    md << "\n## Learning curves (`curves.csv`)\n\n" << kCurvesText << "\n\n";
    for (const auto& [f, svg] : curve_files) md << "![" << f << "](plots/" << f << ".svg)\n\n";
  }
  for (const Table& t : r.tables) {
    if (t.in_markdown && t.section == Section::exposure) markdown_table(md, t);
  }
  for (const Table& t : r.tables) {
    if (t.in_markdown && t.section == Section::detection) markdown_table(md, t);
  }
  if (!roc_files.empty()) {
    md << "\n## Detection: ROC curves (`roc_steps.csv`)\n\n" << kRocText << "\n\n";
    for (const auto& [f, svg] : roc_files) md << "![" << f << "](plots/" << f << ".svg)\n\n";
  }
  md << "\n# Details\n";
  for (const Table& t : r.tables) {
    if (t.in_markdown && t.section == Section::details) markdown_table(md, t);
  }
  return md.str();
}

void html_table(std::ostringstream& h, const Table& t) {
  if (!t.note.empty()) h << "<p>" << html_escape(t.note) << "</p>\n";
  if (t.rows.empty()) {
    h << "<p>(none)</p>\n";
    return;
  }
  const Shown v = shown(t);
  // The box scrolls sideways if a table is still wider than the page; the page itself never does.
  h << "<div class=\"wide\"><table><tr>";
  for (std::size_t i = 0; i < v.columns.size(); ++i) {
    h << (v.text[i] ? "<th class=\"t\">" : "<th>") << html_escape(v.columns[i]) << "</th>";
  }
  h << "</tr>\n";
  for (const auto& row : v.rows) {
    h << "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      h << (v.text[i] ? "<td class=\"t\">" : "<td>") << html_escape(row[i]) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table></div>\n";
}

std::string html_heading(const Table& t) {
  return html_escape(t.title) + (t.csv ? " (" + html_escape(t.name) + ".csv)" : std::string());
}

std::string html(const Report& r, const Figures& forests, const Figures& curves, const Figures& doses, const Figures& rocs) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>Starling report</title>\n<style>\n"
       "body{font-family:sans-serif;margin:1.5em auto;padding:0 1em;max-width:72em}"
       "table{border-collapse:collapse;margin:0.5em 0 1em}"
       "td,th{border:1px solid #bbb;padding:2px 5px;text-align:right;font-size:85%;white-space:nowrap}"
       "th{background:#eee}td.t,th.t{text-align:left}div.wide{max-width:100%;overflow-x:auto}"
       "svg{max-width:100%;height:auto}figure{margin:0.5em 0}details{margin:0.3em 0}"
       "summary{cursor:pointer;font-weight:bold}code{word-break:break-all}\n"
       "</style></head><body>\n<h1>Starling report</h1>\n<p>Run store: <code>"
    << html_escape(r.db) << "</code></p>\n<ul>\n";
  for (const auto& line : r.header) h << "<li>" << html_escape(line) << "</li>\n";
  h << "</ul>\n";
  for (const Table& t : r.tables) {
    if (!t.in_markdown || t.section != Section::headline) continue;
    h << "<h2>" << html_heading(t) << "</h2>\n";
    html_table(h, t);
  }
  auto figures = [&](const char* title, const char* text, const Figures& svgs) {
    if (svgs.empty()) return;
    h << "<h2>" << title << "</h2>\n<p>" << html_escape(text) << "</p>\n";
    for (const auto& [name, svg] : svgs) h << "<figure>" << svg << "<figcaption>" << html_escape(name) << "</figcaption></figure>\n";
  };
  figures("Paired differences, attack minus benign", kForestText, forests);
  figures("Effect against dose", kDoseText, doses);
  figures("Learning curves", kCurvesText, curves);
  for (const Table& t : r.tables) {
    if (!t.in_markdown || t.section != Section::exposure) continue;
    h << "<h2>" << html_heading(t) << "</h2>\n";
    html_table(h, t);
  }
  for (const Table& t : r.tables) {
    if (!t.in_markdown || t.section != Section::detection) continue;
    h << "<h2>" << html_heading(t) << "</h2>\n";
    html_table(h, t);
  }
  figures("Detection: ROC curves", kRocText, rocs);
  h << "<h2>Details</h2>\n<p>Per-run and per-cell tables, collapsed: click a title to open it.</p>\n";
  for (const Table& t : r.tables) {
    if (!t.in_markdown || t.section != Section::details) continue;
    h << "<details><summary>" << html_heading(t) << "</summary>\n";
    html_table(h, t);
    h << "</details>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

// Runs `gnuplot script`; its stderr goes to log. Returns the exit status (-1 if it did not run,
// -2 if it had not ended after gnuplot_seconds(), or a handled signal arrived, and it was killed: a
// gnuplot that never returns, say one waiting on a terminal, must not hang the report).
int gnuplot_seconds() {
  // STARLING_GNUPLOT_TIMEOUT (seconds, default 60): for a slow machine, and for the test of the limit.
  const char* v = std::getenv("STARLING_GNUPLOT_TIMEOUT");
  const int s = v ? std::atoi(v) : 0;
  return s > 0 ? s : 60;
}
int run_gnuplot(const fs::path& script, const fs::path& log) {
  const int limit_s = gnuplot_seconds();
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int null_in = ::open("/dev/null", O_RDONLY);
    const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null_in < 0 || err < 0) ::_exit(126);
    ::dup2(null_in, 0);
    ::dup2(err, 1);
    ::dup2(err, 2);
    ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  for (int waited_ms = 0;; waited_ms += 20) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return -1;
    // A handled signal (SIGTERM to this process alone): stop gnuplot now, the caller throws.
    if (waited_ms >= limit_s * 1000 || interrupt_signal() != 0) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      return -2;
    }
    ::usleep(20'000);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// gnuplot single-quoted string: a quote is doubled.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += c;
  }
  out += '\'';
  return out;
}

std::string render(const std::string& stem, const std::string& body, const fs::path& dir,
                   const std::vector<fs::path>& data_files, int width, int height);

// One colour per attack in every figure (benign is always blue, anti-correlated always red); other
// names take the remaining colours in order.
std::string attack_colour(const std::string& attack, std::size_t index) {
  static const std::pair<const char*, const char*> kFixed[] = {{"none", "#7f7f7f"},     {"benign", "#1f77b4"},
                                                                {"random", "#9467bd"},   {"anti-correlated", "#d62728"},
                                                                {"human-like", "#ff7f0e"}};
  for (const auto& [name, colour] : kFixed) {
    if (attack == name) return colour;
  }
  static const char* const kOthers[] = {"#2ca02c", "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  return kOthers[index % 5];
}

// Writes plots/<stem>.svg and .png for one plot; returns the SVG text.
std::string plot(const CurvePlot& p, const fs::path& dir) {
  // The y range from the data (bands and published levels included), padded, within [0, 1].
  double lo = 1, hi = 0;
  bool band = false;
  for (const CurveLine& l : p.lines) {
    const bool has_band = l.seeds >= 2;
    band = band || has_band;
    for (std::size_t k = 0; k < l.mean.size(); ++k) {
      lo = std::min(lo, has_band ? l.low[k] : l.mean[k]);
      hi = std::max(hi, has_band ? l.high[k] : l.mean[k]);
    }
  }
  // Published levels only where the curves reach at least half their env steps (a 1M level beside
  // a 30k curve would squeeze the curve into a corner); curve_references.csv lists them all.
  double reach = 0;
  for (const CurveLine& l : p.lines) {
    if (!l.env_steps.empty()) reach = std::max(reach, l.env_steps.back());
  }
  std::vector<ReferencePoint> refs;
  for (const ReferencePoint& r : p.references) {
    if (r.env_steps > 2 * reach) continue;
    refs.push_back(r);
    lo = std::min(lo, r.success);
    hi = std::max(hi, r.success);
  }
  if (hi < lo) lo = 0, hi = 1;
  const double pad = std::max(0.02, 0.08 * (hi - lo));
  lo = std::max(0.0, lo - pad);
  hi = std::min(1.0, hi + pad);
  std::ostringstream gp;
  gp << "set datafile separator ','\nset xlabel 'env steps'\nset ylabel 'success rate'\nset yrange [" << csv_cell(lo) << ":"
     << csv_cell(hi) << "]\nset grid\nset key below horizontal noenhanced\nset style fill transparent solid 0.2 noborder\n"
     << "set offsets graph 0, graph 0.03, 0, 0\nset title "
     << gp_quote(p.scenario + ", " + p.algorithm + ": success vs env steps" +
                 (band ? " (mean over seeds, 95% bootstrap band)" : " (one seed per line)"))
     << " noenhanced\n";
  std::string plot_cmd = "plot ";
  std::vector<fs::path> data_files;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const CurveLine& l = p.lines[i];
    const fs::path data = dir / (p.stem + "_" + std::to_string(i) + ".dat");
    data_files.push_back(data);
    std::ostringstream d;
    for (std::size_t k = 0; k < l.mean.size(); ++k) {
      d << csv_cell(l.env_steps[k]) << "," << csv_cell(l.mean[k]) << "," << csv_cell(l.low[k]) << ","
        << csv_cell(l.high[k]) << "\n";
    }
    write_file(data, d.str());
    const std::string colour = gp_quote(attack_colour(l.attack, i));
    if (l.seeds >= 2) plot_cmd += gp_quote(data.string()) + " using 1:3:4 with filledcurves lc rgb " + colour + " notitle, ";
    plot_cmd += gp_quote(data.string()) + " using 1:2 with linespoints pt 7 ps 0.4 lw 2 lc rgb " + colour + " title " +
                gp_quote(l.attack + " (" + std::to_string(l.seeds) + (l.seeds == 1 ? " seed)" : " seeds)")) +
                (i + 1 < p.lines.size() ? ", " : "");
  }
  if (!refs.empty()) {
    // Published benign levels: one marker each, labelled beside it.
    const fs::path refs_file = dir / (p.stem + "_refs.dat");
    std::ostringstream d;
    for (const ReferencePoint& r : refs) {
      d << csv_cell(r.env_steps) << "," << csv_cell(r.success) << "\n";
      gp << "set label " << gp_quote(r.label) << " at " << csv_cell(r.env_steps) << "," << csv_cell(r.success)
         << " right offset -1,0.6 font ',9' tc rgb 'black' noenhanced\n";
    }
    write_file(refs_file, d.str());
    data_files.push_back(refs_file);
    plot_cmd += (p.lines.empty() ? "" : ", ") + gp_quote(refs_file.string()) +
                " using 1:2 with points pt 13 ps 1.6 lc rgb 'black' title 'published benign levels'";
  }
  return render(p.stem, gp.str() + plot_cmd + "\n", dir, data_files, 800, 460);
}

// A forest plot: every cell's paired difference as a point with its 95% interval (one row per
// cell), the study's difference as a hollow square on the same row, 0 as a dashed line.
std::string forest(const ForestPlot& f, const fs::path& dir) {
  const fs::path data = dir / (f.stem + ".dat");
  std::ostringstream d;
  const std::size_t n = f.rows.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ForestRow& r = f.rows[i];
    // Top row first: y counts down.
    d << (n - i) << "," << csv_cell(r.mean) << "," << csv_cell(r.low) << "," << csv_cell(r.high) << ","
      << (r.has_study ? csv_cell(r.study) : std::string("NaN")) << ",";
    for (const char c : r.label) d << (c == ',' || c == '\n' ? ' ' : c);  // the data's separator
    d << "\n";
  }
  write_file(data, d.str());
  std::ostringstream gp;
  const int height = static_cast<int>(std::max<std::size_t>(220, 90 + 26 * n));
  gp << "set datafile separator ','\nset datafile missing 'NaN'\nset grid xtics\nset key outside bottom center horizontal noenhanced\n"
     << "set offsets graph 0.05, graph 0.05, 0, 0\n"
     << "set yrange [0.3:" << static_cast<double>(n) + 0.7 << "]\nset ytics noenhanced font ',10'\nset xlabel "
     << gp_quote(f.metric + " rate, attack minus benign (paired by seed)") << "\n"
     << "set title " << gp_quote("Attack minus benign, victims' " + f.metric + " (" +
                                 (f.command == "train" ? "end of training" : "eval runs") + "), 95% bootstrap intervals")
     << " noenhanced\nset arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb '#555555'\n"
     << "plot " << gp_quote(data.string()) << " using 2:1:3:4:ytic(6) with xerrorbars pt 7 ps 0.9 lw 1.5 lc rgb '#1f77b4' "
     << "title 'Starling: mean and 95% interval', " << gp_quote(data.string())
     << " using 5:1 with points pt 4 ps 1.4 lw 1.5 lc rgb '#d62728' title 'the study (one run)'\n";
  return render(f.stem, gp.str(), dir, {data}, 900, height);
}

// Effect against dose: per victim algorithm, its cells' differences with 95% intervals against the
// poisoned share on a log axis, each marker labelled with its attack; 0 as a dashed line.
std::string dose(const DosePlot& p, const fs::path& dir) {
  std::map<std::string, std::vector<const DosePoint*>> by_algo;
  for (const DosePoint& q : p.points) by_algo[q.algorithm].push_back(&q);
  std::vector<fs::path> data_files;
  std::ostringstream gp;
  gp << "set datafile separator ','\nset logscale x 10\nset format x '10^{%L}'\nset grid\n"
     << "set key outside bottom center horizontal noenhanced\nset offsets graph 0.08, graph 0.3, graph 0.08, graph 0.08\n"
     << "set xlabel 'poisoned share of all transitions trained on (log scale)'\n"
     << "set ylabel 'victims success, attack minus benign'\nset title "
     << gp_quote("Effect against dose, " + p.scenario + " (end of training, paired by seed, 95% bootstrap intervals)")
     << " noenhanced\nset arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2 lc rgb '#555555'\n";
  std::string plot_cmd = "plot ";
  std::size_t k = 0;
  static const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"};
  for (const auto& [algo, points] : by_algo) {
    const fs::path data = dir / (p.stem + "_" + std::to_string(k) + ".dat");
    std::ostringstream d;
    for (const DosePoint* q : points) {
      d << csv_cell(q->share) << "," << csv_cell(q->mean) << "," << csv_cell(q->low) << "," << csv_cell(q->high) << ",";
      const std::string attack = q->label.substr(algo.size() + 1);
      for (const char c : attack) d << (c == ',' || c == '\n' ? ';' : c);
      d << "\n";
    }
    write_file(data, d.str());
    data_files.push_back(data);
    const std::string colour = kColours[k % 5];
    plot_cmd += std::string(k ? ", " : "") + gp_quote(data.string()) + " using 1:2:3:4 with yerrorbars pt 7 ps 1 lw 1.5 lc rgb '" +
                colour + "' title " + gp_quote(algo) + ", " + gp_quote(data.string()) +
                " using 1:2:5 with labels left offset 0.8,0 font ',8' tc rgb '" + colour + "' notitle noenhanced";
    ++k;
  }
  return render(p.stem, gp.str() + plot_cmd + "\n", dir, data_files, 900, 520);
}

// A step-level ROC figure: one curve per attack (its colour) and detector (solid neighbour, dashed
// action), the chance diagonal dotted, each curve's AUC in its legend entry.
std::string roc(const RocPlot& p, const fs::path& dir) {
  std::ostringstream gp;
  gp << "set datafile separator ','\nset xlabel 'false positive rate (other steps flagged)'\n"
     << "set ylabel 'true positive rate (attacked steps flagged)'\nset xrange [0:1]\nset yrange [0:1]\nset size ratio -1\n"
     << "set grid\nset key inside right bottom vertical opaque box noenhanced font ',10'\nset title "
     << gp_quote(p.scenario + ", " + p.algorithm + ": step-level ROC of the detectors") << " noenhanced\n"
     << "set arrow from 0,0 to 1,1 nohead dt 3 lc rgb '#888888'\n";
  std::string plot_cmd = "plot ";
  std::vector<fs::path> data_files;
  std::vector<std::string> attacks;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    const RocLine& l = p.lines[i];
    const fs::path data = dir / (p.stem + "_" + std::to_string(i) + ".dat");
    data_files.push_back(data);
    std::ostringstream d;
    for (std::size_t k = 0; k < l.fpr.size(); ++k) d << csv_cell(l.fpr[k]) << "," << csv_cell(l.tpr[k]) << "\n";
    write_file(data, d.str());
    if (std::find(attacks.begin(), attacks.end(), l.attack) == attacks.end()) attacks.push_back(l.attack);
    const auto index = static_cast<std::size_t>(std::find(attacks.begin(), attacks.end(), l.attack) - attacks.begin());
    // The settings' id only where the figure holds the detector under more than one setting.
    const bool several = std::any_of(p.lines.begin(), p.lines.end(), [&](const RocLine& o) {
      return o.detector == l.detector && o.settings != l.settings;
    });
    std::string title = l.attack + ", " + l.detector +
                        (several ? " (settings " + std::to_string(l.settings) + ")" : "") + ", AUC " + display_cell(l.auc);
    plot_cmd += gp_quote(data.string()) + " using 1:2 with lines lw 2 dt " + (l.detector == "action" ? "2" : "1") +
                " lc rgb " + gp_quote(attack_colour(l.attack.substr(0, l.attack.find(" (")), index)) + " title " + gp_quote(title) +
                (i + 1 < p.lines.size() ? ", " : "");
  }
  return render(p.stem, gp.str() + plot_cmd + "\n", dir, data_files, 640, 600);
}

// Runs a plot script (everything but the terminal lines) into plots/<stem>.svg and .png, removes
// its data files, script and log; returns the SVG text.
std::string render(const std::string& stem, const std::string& body, const fs::path& dir,
                   const std::vector<fs::path>& data_files, int width, int height) {
  const fs::path svg = dir / (stem + ".svg"), png = dir / (stem + ".png");
  const std::string size = std::to_string(width) + "," + std::to_string(height);
  std::ostringstream gp;
  gp << "set terminal svg size " << size << " font 'sans,12' background rgb 'white'\nset output " << gp_quote(svg.string())
     << "\n" << body << "set output\n"
     << "set terminal pngcairo size " << size << " font 'sans,10' background rgb 'white'\nset output "
     << gp_quote(png.string()) << "\nreplot\nset output\n";
  const fs::path script = dir / (stem + ".gp"), log = dir / (stem + ".log");
  write_file(script, gp.str());
  const int rc = run_gnuplot(script, log);
  // A signal to the process group stops gnuplot too: that is the interruption, not a gnuplot fault.
  throw_if_interrupted("while drawing " + stem);
  const std::string err = read_file(log);
  if (rc != 0 || !fs::exists(svg) || !fs::exists(png)) {
    if (rc == -2) {
      throw SimulationError("report: gnuplot had not finished " + stem + " after " + std::to_string(gnuplot_seconds()) +
                            " s and was stopped; check the gnuplot on PATH, or pass --no-plots");
    }
    throw SimulationError("report: gnuplot failed on " + stem + " (exit " + std::to_string(rc) + "): " + err);
  }
  for (const fs::path& f : data_files) fs::remove(f);
  fs::remove(script);
  fs::remove(log);
  const std::string text = read_file(svg);
  const auto start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);  // drop the XML prolog and DOCTYPE
}

// A fresh directory named like `<parent>/.<name>.<tag>-XXXXXX`.
fs::path sibling_temp(const fs::path& out, const std::string& tag) {
  std::string name = ".";
  name += out.filename().string();
  name += '.';
  name += tag;
  name += "-XXXXXX";
  std::string tmpl = (out.parent_path() / name).string();
  if (!::mkdtemp(tmpl.data())) {
    throw InputError("--out: cannot create a directory in '" + out.parent_path().string() + "' (" +
                     std::strerror(errno) + "); pass an --out in a writable directory");
  }
  return tmpl;
}

fs::path absolute_out(const std::string& out_dir) {
  fs::path out = fs::absolute(fs::path(out_dir)).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "dir/" -> "dir"
  return out;
}

}  // namespace

std::string csv_cell(const Cell& c) {
  if (std::holds_alternative<std::monostate>(c)) return "";
  if (const auto* i = std::get_if<std::int64_t>(&c)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&c)) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, *d);
    return std::string(buf, res.ptr);
  }
  const std::string& s = std::get<std::string>(c);
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

std::string display_cell(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) {
    // Small shares (triggered steps over all agent steps) keep 3 significant digits instead of
    // rounding to 0.000; float noise below 1e-9 shows as 0.
    char buf[64];
    const double a = std::fabs(*d);
    if (a >= 1e-9 && a < 0.0005) {
      std::snprintf(buf, sizeof buf, "%.2e", *d);
      return buf;
    }
    std::snprintf(buf, sizeof buf, "%.3f", a < 1e-9 ? 0.0 : *d);
    return buf;
  }
  if (const auto* text = std::get_if<std::string>(&c)) return *text;  // as it reads, not CSV-quoted
  return csv_cell(c);
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path exe = fs::path(dir.empty() ? "." : dir) / "gnuplot";
    if (::access(exe.c_str(), X_OK) == 0 && !fs::is_directory(exe)) return true;
  }
  return false;
}

// The marker a report folder carries: the files the report wrote, one relative path per line.
// Only a folder whose every entry the marker lists is ever replaced: a report never deletes what
// it did not write.
constexpr const char* kMarker = ".starling-report";

// The entries of a report folder that its marker does not list ("" when there are none or the
// folder is empty); "(no marker)" when it has none.
std::string foreign_entry(const fs::path& out) {
  std::error_code ec;
  if (fs::is_empty(out, ec)) return "";
  std::set<std::string> listed{kMarker};
  {
    std::ifstream in(out / kMarker);
    if (!in) return "(no marker)";
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) listed.insert(line);
    }
  }
  for (auto it = fs::recursive_directory_iterator(out, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) return "(unreadable)";
    const std::string rel = fs::relative(it->path(), out, ec).generic_string();
    if (it->is_directory(ec)) {
      if (!listed.count(rel + "/")) return rel + "/";
      continue;
    }
    if (!listed.count(rel)) return rel;
  }
  return "";
}

void check_out_dir(const std::string& out_dir) {
  if (out_dir.empty()) throw InputError("--out must name a directory");
  const fs::path out = absolute_out(out_dir);
  const fs::path parent = out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw InputError("--out '" + out_dir + "': its parent '" + parent.string() +
                     (fs::exists(parent, ec) ? "' is not a directory" : "' does not exist") +
                     "; create that directory or pass another --out");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw InputError("--out '" + out_dir + "': its parent directory '" + parent.string() +
                     "' is not writable; pass an --out in a writable directory");
  }
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) {
      throw InputError("--out '" + out_dir + "' is a file, not a directory; pass a directory for the report");
    }
    const std::string foreign = foreign_entry(out);
    if (foreign == "(no marker)") {
      throw InputError("--out '" + out_dir + "' holds files but no earlier report of starling report (no " + kMarker +
                       " marker); a report replaces its --out directory and never deletes what it did not write, so "
                       "pass a new or empty one");
    }
    if (!foreign.empty()) {
      throw InputError("--out '" + out_dir + "' holds an earlier report and files it did not write (" + foreign +
                       "); a report never deletes what it did not write: move them out, or pass a new or empty --out");
    }
  }
}

Written write_report(const Report& report, const std::string& out_dir, const WriteDef& def) {
  check_out_dir(out_dir);
  const fs::path out = absolute_out(out_dir);
  const fs::path tmp = sibling_temp(out, "tmp");
  Written w;
  try {
    // A handled signal (the CLI installs the handlers) stops the write between files; the
    // temporary folder is removed below, so nothing is left behind.
    for (const Table& t : report.tables) {
      if (!t.csv) continue;
      throw_if_interrupted("while writing " + t.name + ".csv");
      write_file(tmp / (t.name + ".csv"), csv_text(t));
      ++w.csv_files;
    }
    Figures forest_svgs, curve_svgs, dose_svgs, roc_svgs;
    if (def.plots) {
      fs::create_directory(tmp / "plots");
      // Every plot of a group drawn into plots/, its stem and SVG kept for the documents.
      const auto draw = [&](const auto& plots, auto&& render_one, Figures& figures) {
        for (const auto& p : plots) {
          figures.emplace_back(p.stem, render_one(p, tmp / "plots"));
          ++w.plots;
        }
      };
      draw(report.forests, forest, forest_svgs);
      draw(report.plots, plot, curve_svgs);
      draw(report.doses, dose, dose_svgs);
      draw(report.rocs, roc, roc_svgs);
    }
    throw_if_interrupted("before writing report.md");
    write_file(tmp / "report.md", markdown(report, forest_svgs, curve_svgs, dose_svgs, roc_svgs));
    write_file(tmp / "report.html", html(report, forest_svgs, curve_svgs, dose_svgs, roc_svgs));
    {
      std::string listed;
      std::error_code ec;
      for (const auto& e : fs::recursive_directory_iterator(tmp)) {
        listed += fs::relative(e.path(), tmp, ec).generic_string() + (e.is_directory() ? "/" : "") + "\n";
      }
      write_file(tmp / kMarker, listed);
    }
    // mkdtemp made it 0700; a report folder is as readable as any other file the umask allows.
    {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      fs::permissions(tmp, static_cast<fs::perms>(0777 & ~mask), fs::perm_options::replace);
      if (fs::exists(tmp / "plots")) fs::permissions(tmp / "plots", static_cast<fs::perms>(0777 & ~mask), fs::perm_options::replace);
    }
    throw_if_interrupted("before moving the report into place");
    // Into place: an earlier report moves aside first and is removed once the new one is there.
    fs::path old;
    if (fs::exists(out)) {
      old = sibling_temp(out, "old");
      fs::remove(old);
      fs::rename(out, old);
    }
    fs::rename(tmp, out);
    if (!old.empty()) fs::remove_all(old);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  return w;
}

}  // namespace starling::report
