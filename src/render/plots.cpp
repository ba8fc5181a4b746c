#include "gridnbv/render/plots.hpp"

#include <cstdlib>
#include <fstream>

#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/text_file.hpp"

namespace gridnbv {

namespace {

const char* kPlotPy =
    R"PY(# Written by gridnbv benchmark: coverage curves per world (python3-matplotlib).
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
runs = {}
with open(os.path.join(out, "curves.csv")) as f:
    for r in csv.DictReader(f):
        key = (r["world"], r["planner"], int(r["seed"]))
        runs.setdefault(key, []).append((int(r["scan"]), float(r["time_s"]), float(r["floor"]), float(r["walls"])))
worlds = sorted({k[0] for k in runs})
os.makedirs(os.path.join(out, "plots"), exist_ok=True)

def step_at(xs, ys, x):
    # coverage held from one depth image to the next, and after the last
    v = 0.0
    for xi, yi in zip(xs, ys):
        if xi > x:
            break
        v = yi
    return v

for w in worlds:
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharey="row")
    planners = sorted({k[1] for k in runs if k[0] == w}, key=lambda p: ["strand", "frontier", "volumetric"].index(p) if p in ["strand", "frontier", "volumetric"] else 9)
    for col, (xi, xlabel) in enumerate([(1, "mission time [s]"), (0, "depth images")]):
        for row, (yi, ylabel) in enumerate([(2, "floor coverage [%]"), (3, "wall coverage [%]")]):
            ax = axes[row][col]
            for p in planners:
                curves = [sorted(v) for k, v in runs.items() if k[0] == w and k[1] == p]
                if not curves:
                    continue
                xmax = max(c[-1][xi] for c in curves)
                grid = [xmax * i / 200.0 for i in range(201)]
                vals = [[100 * step_at([q[xi] for q in c], [q[yi] for q in c], x) for x in grid] for c in curves]
                med = [sorted(col_)[len(col_) // 2] for col_ in zip(*vals)]
                lo = [min(col_) for col_ in zip(*vals)]
                hi = [max(col_) for col_ in zip(*vals)]
                line, = ax.plot(grid, med, label="%s (%d seeds)" % (p, len(curves)))
                ax.fill_between(grid, lo, hi, color=line.get_color(), alpha=0.15)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.set_ylim(0, 101)
            ax.grid(alpha=0.3)
            if row == 0 and col == 0:
                ax.legend(loc="lower right")
    fig.suptitle("%s: coverage (median over seeds, band: min to max)" % w)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", w + ".png"), dpi=90)
    plt.close(fig)
    print(w)
)PY";

}  // namespace

PlotResult make_benchmark_plots(const std::filesystem::path& out) {
  const std::string script = (out / "plot.py").string();
  write_file_atomic(script, [](std::ostream& f) { f << kPlotPy; });
  // Debian's interpreter first: that is where make deps puts matplotlib (a pyenv or venv python3
  // earlier on PATH may lack it).
  const std::string py = std::ifstream("/usr/bin/python3").good() ? "/usr/bin/python3" : "python3";
  const std::string cmd =
      py + " '" + script + "' '" + out.string() + "' > '" + (out / "plot.log").string() + "' 2>&1";
  PlotResult r;
  if (std::system(cmd.c_str()) != 0) {
    r.error =
        last_line_of((out / "plot.log").string()) + " (make deps installs python3-matplotlib)";
    r.markdown = "Plots skipped: " + r.error + ".\n";
    return r;
  }
  r.markdown = "Coverage plots:\n\n";
  std::ifstream in(out / "plot.log");
  std::string w;
  while (std::getline(in, w))
    if (!w.empty()) r.markdown += "![" + w + "](plots/" + w + ".png)\n";
  r.markdown += "\n";
  return r;
}

}  // namespace gridnbv
