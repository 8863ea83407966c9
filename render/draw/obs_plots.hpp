#pragma once
// Adapter from the observables (vg::obs) to the renderer's generic plot data: the live profile
// panels beside the box (eta/eta0, T with Tx and Ty, A, gamma for mixtures, P_yy) and the
// distribution column (P(c_x) against the Gaussian on a log axis, mu(alpha_1d)).

#include "engine/observables/pdf_table.hpp"
#include "engine/observables/profiles.hpp"
#include "render/draw/plot.hpp"

namespace vg::render {

// `eta0` is the mean packing fraction that normalises eta(y). `cx` and `alpha1d` may be null
// (that panel is then left out). Columns missing from a table are left out too.
PlotPanels observable_panels(const obs::Profiles& profiles, double eta0, const obs::PdfTable* cx,
                             const obs::PdfTable* alpha1d);

}  // namespace vg::render
