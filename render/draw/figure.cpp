#include "render/draw/figure.hpp"

#include <cmath>
#include <stdexcept>

#include "render/draw/imgui_layer.hpp"
#include "render/draw/plot_draw.hpp"
#include "render/draw/renderer.hpp"
#include "render/gl/gl_program.hpp"

namespace vg::render {
namespace {

constexpr float kLeft = 64.0f;  // y tick labels
constexpr float kRight = 16.0f;
constexpr float kTitle = 24.0f;  // the figure's title line
constexpr float kAbove = 20.0f;  // each panel's title / y label
constexpr float kBelow = 38.0f;  // x tick labels and x label

}  // namespace

struct FigureRenderer::Impl {
    Framebuffer target;
    ImGuiLayer overlay;
    Impl(int w, int h) : target(w, h) {}
};

FigureRenderer::FigureRenderer(int width, int height) : width_(width), height_(height) {
    if (width < kMinFrameSide || height < kMinFrameSide || width > kMaxFrameSide || height > kMaxFrameSide)
        throw std::invalid_argument("figure size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside " + std::to_string(kMinFrameSide) + ".." +
                                    std::to_string(kMaxFrameSide) + " pixels per side");
    impl_ = std::make_unique<Impl>(width, height);
}

FigureRenderer::~FigureRenderer() = default;

void FigureRenderer::render(const Figure& figure, Image& out) {
    impl_->target.bind();
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGuiLayer& ui = impl_->overlay;
    ImDrawList& list = ui.begin(width_, height_);
    const float fs = ui.font_size();
    const float w = static_cast<float>(width_), h = static_cast<float>(height_);
    float top = 6.0f;
    if (!figure.title.empty()) {
        draw_text(list, ui.font(), fs, ImVec2(8.0f, top), figure.title, 0.0f, 0.0f);
        top += kTitle;
    }
    float total = 0.0f;
    for (const FigurePanel& p : figure.panels) total += std::max(p.weight, 0.0f);
    const float room = h - top;
    float y = top;
    for (const FigurePanel& p : figure.panels) {
        const float share = total > 0 ? room * std::max(p.weight, 0.0f) / total : 0.0f;
        PlotLayout layout;
        layout.data = {kLeft, std::round(y + kAbove), w - kRight, std::round(y + share - kBelow)};
        if (layout.data.y1 - layout.data.y0 > 16) draw_plot(list, ui.font(), fs, p.plot, layout);
        y += share;
    }
    ui.end();
    impl_->target.read(out);
}

}  // namespace vg::render
