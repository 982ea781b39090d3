#pragma once
// Figures: a gnuplot script per figure, always written, rendered to PNG when gnuplot is
// installed (the bootstrap script installs gnuplot-nox).

#include <string>

namespace cdpr::studies {

/// True when `gnuplot` is on PATH (checked once).
bool gnuplot_available();

/// Writes DIR/NAME.gp (the script should `set output "NAME.png"`; paths are relative to DIR)
/// and, when gnuplot is available, queues it for rendering by one background thread, so that
/// the study goes on computing meanwhile. Returns true when queued. The script is written before
/// it returns; the PNG exists after wait_for_figures().
bool write_figure(const std::string& dir, const std::string& name, const std::string& script);

/// Blocks until every queued figure is rendered. Every command calls it before it returns (and
/// report.html before it inlines the figures).
void wait_for_figures();

/// Waits for the figures when it goes out of scope, however the scope ends.
struct FigureWait {
  FigureWait() = default;
  FigureWait(const FigureWait&) = delete;
  FigureWait& operator=(const FigureWait&) = delete;
  ~FigureWait() { wait_for_figures(); }
};

/// Wall time this process has spent rendering figures with gnuplot, s (--timing).
double figure_seconds();

/// Quotes a string for a gnuplot script.
std::string gnuplot_quote(const std::string& text);

}  // namespace cdpr::studies
