#pragma once
// A figure of plots alone (no box): panels stacked top to bottom, sharing the frame's width, drawn
// with the same ImGui plot widget as the live panels, offscreen into an Image. `vibrogas compare`
// draws its overlays with it.
//
//   auto context = vg::render::create_osmesa_context();
//   vg::render::activate(*context);
//   vg::render::FigureRenderer figures(900, 640);
//   figures.render(figure, image);

#include <memory>
#include <string>
#include <vector>

#include "render/draw/plot.hpp"
#include "render/output/image.hpp"

namespace vg::render {

struct FigurePanel {
    PlotData plot;
    float weight = 1.0f;  // share of the height, relative to the other panels
};

struct Figure {
    std::string title;  // one line across the top
    std::vector<FigurePanel> panels;
};

class FigureRenderer {
  public:
    // Requires a current, activated GL context. Throws std::invalid_argument for a size outside
    // kMinFrameSide..kMaxFrameSide (renderer.hpp).
    FigureRenderer(int width, int height);
    ~FigureRenderer();
    FigureRenderer(const FigureRenderer&) = delete;
    FigureRenderer& operator=(const FigureRenderer&) = delete;

    void render(const Figure& figure, Image& out);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    int width_, height_;
};

}  // namespace vg::render
