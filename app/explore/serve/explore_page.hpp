#pragma once
// The browser page of `explore --serve` (app/explore/web/explore.html), compiled into the binary.

#include <string_view>

namespace vg::app::explore {

std::string_view explore_page();

}  // namespace vg::app::explore
