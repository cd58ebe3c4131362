#include "reports/plots_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/core/output_file.h"
#include "reports/plots.h"
#include "reports/process.h"

namespace solobench::reports::detail {

namespace {

namespace fs = std::filesystem;

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string Comment(const std::string& text) {
  std::string out = "# ";
  for (char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out + "\n";
}

int BeginBlock(Figure& f, const std::string& what) {
  if (f.blocks > 0) f.data << "\n\n";
  f.data << Comment("series: " + what);
  return f.blocks++;
}

void FixDegenerateRange(Figure& f, const char* axis, const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return;
  const double mid = 0.5 * (lo + hi);
  if (hi - lo > 1e-9 * std::max(1.0, std::fabs(mid))) return;
  const double pad = std::max(1.0, 0.1 * std::fabs(mid));
  f.body.push_back(std::string("set ") + axis + "range [" + Num(mid - pad) + ":" + Num(mid + pad) +
                   "]");
}

std::string JoinPlot(const std::vector<std::string>& items) {
  std::string out = "plot ";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", \\\n       " : "") + items[i];
  return out;
}

PlotResult Draw(Figure& f, const fs::path& dir, const std::string& base,
                const PlotOptions& options) {
  if (base.empty() || base != PlotFileName(base))
    throw std::invalid_argument("plot base name \"" + base +
                                "\" is not file-safe (PlotFileName gives \"" + PlotFileName(base) +
                                "\")");
  if (!options.svg && !options.png)
    throw std::invalid_argument("PlotOptions: neither svg nor png asked for");
  core::CreateDirectories(dir);
  PlotResult r;
  r.title = f.title;
  r.series = f.series;
  r.skipped = f.skipped;
  r.script = dir / (base + ".gp");
  r.data = dir / (base + ".dat");
  core::WriteFileAtomically(r.data, f.data.str());

  std::string formats;
  if (options.svg) formats += "svg";
  if (options.png) formats += formats.empty() ? "png" : " png";
  const std::string size =
      std::to_string(options.width_px) + "," + std::to_string(options.height_px);
  std::ostringstream gp;
  gp << "# " << base << ".gp: written by solobench; the numbers are in " << base << ".dat.\n"
     << "# Edit and run `gnuplot " << base << ".gp` in this folder to restyle the figure.\n"
     << "set encoding utf8\n"
     << "data = " << Quote(base + ".dat") << "\n"
     << "if (!exists(\"out\")) out = " << Quote(base) << "\n"
     << "do for [fmt in " << Quote(formats) << "] {\n"
     << "  if (fmt eq \"svg\") {\n"
     << "    set terminal svg size " << size
     << " fixed noenhanced font \"sans,12\" background \"#ffffff\"\n"
     << "  } else {\n"
     << "    if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
     << "      set terminal pngcairo size " << size
     << " noenhanced font \"sans,10\" background \"#ffffff\"\n"
     << "    } else {\n"
     << "      set terminal png size " << size << " noenhanced\n"
     << "    }\n"
     << "  }\n"
     << "  set output out . \".\" . fmt\n"
     << "  set title " << Quote(f.title) << "\n"
     << "  set grid\n";
  for (const auto& line : f.body) gp << "  " << line << "\n";
  gp << "  unset output\n"
     << "}\n";
  core::WriteFileAtomically(r.script, gp.str());

  // drawn under a temporary name, then renamed: a failed gnuplot leaves the old figure
  const std::string out = core::TemporaryBeside(dir / (base + ".svg")).stem().string();
  const ProcessResult run =
      RunProcess({options.gnuplot, "-e", "out = " + Quote(out), base + ".gp"}, dir);
  if (options.svg) r.svg = dir / (base + ".svg");
  if (options.png) r.png = dir / (base + ".png");
  if (run.exit_status != 0 || !Trim(run.err).empty()) {
    std::error_code ec;
    for (const char* ext : {".svg", ".png"}) fs::remove(dir / (out + ext), ec);
    throw std::runtime_error("gnuplot " + r.script.string() + " failed (exit status " +
                             std::to_string(run.exit_status) + "): " + Trim(run.err));
  }
  for (const auto& p : {r.svg, r.png})
    if (!p.empty()) core::CommitTemporary(dir / (out + p.extension().string()), p);
  return r;
}

PlotResult DrawOrThrow(Figure& f, const char* what, const fs::path& dir, const std::string& base,
                       const PlotOptions& options) {
  if (f.series.empty()) {
    std::string why;
    for (const auto& s : f.skipped) why += (why.empty() ? "" : "; ") + s;
    throw std::invalid_argument(std::string(what) + ": nothing to plot" +
                                (why.empty() ? "" : " (" + why + ")"));
  }
  return Draw(f, dir, base, options);
}

const std::vector<double>* Column(const SeriesTable& t, const std::string& name) {
  const auto it = t.values.find(name);
  return it == t.values.end() ? nullptr : &it->second;
}

}  // namespace solobench::reports::detail
