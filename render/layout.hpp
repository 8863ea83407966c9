#pragma once
// Where the box lands in a frame. Box point (x, y) (y up) is drawn at pixel column
// left + scale * x and pixel row top + scale * (ly - y) counted from the top of the picture.

namespace vg::render {

struct BoxLayout {
    double left = 0.0;    // pixel column of x = 0
    double top = 0.0;     // pixel row (from the top of the picture) of y = ly
    double scale = 1.0;   // pixels per box unit (reference diameter)
    double lx = 0.0, ly = 0.0;
    double wall_px = 8.0; // thickness of the wall bands drawn outside the box
    int frame_height = 0;

    double pixel_x(double x) const { return left + scale * x; }
    double pixel_row(double y) const { return top + scale * (ly - y); }
    double width_px() const { return scale * lx; }
    double height_px() const { return scale * ly; }
    // Pixel of box point (0, 0) with GL's bottom-left origin.
    double gl_origin_x() const { return left; }
    double gl_origin_y() const { return static_cast<double>(frame_height) - (top + scale * ly); }
};

}  // namespace vg::render
