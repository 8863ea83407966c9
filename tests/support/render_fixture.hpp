#pragma once
// Shared by the renderer tests: a GL context or a reasoned skip, and fixed hand-built states
// (no engine run), so images depend only on the renderer.

#include <memory>
#include <string>

#include "engine/observables/pdf_table.hpp"
#include "engine/snapshot.hpp"
#include "render/draw/plot.hpp"
#include "render/gl/gl_context.hpp"

namespace vg::testing {

// An activated context (OSMesa by default), or nullptr with `why` set (the caller skips with that
// reason).
std::unique_ptr<render::GlContext> try_context(std::string& why,
                                               render::GlBackend backend = render::GlBackend::OsMesa);

// A fixed two-species state in a 40 x 24 box: a jittered lattice of 150 disks (diameters 1 and
// 1.6), disks across the periodic x edge and touching both walls, vibrating bottom, thermal top.
Snapshot fixed_state();

// N equal disks at packing fraction eta in a 16:9 box (for benchmarks), deterministic.
Snapshot dense_state(std::size_t n, double eta);

// Synthetic profile and distribution plots (shapes, not physics) for the plot-panel golden.
render::PlotPanels fixed_panels(double ly);

// Synthetic distributions as `vibrogas render` plots them (shapes, not physics): P(c_x) with a
// stretched-exponential tail beside its Gaussian, and mu(alpha_1d) over -10..10 in bins of 0.05.
obs::PdfTable fixed_cx_table();
obs::PdfTable fixed_alpha1d_table();

}  // namespace vg::testing
