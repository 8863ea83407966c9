#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {

const std::vector<Item>& paper_items() {
    static const std::vector<Item> items = [] {
        std::vector<Item> v;
        add_mono_items(v);
        add_mixture_items(v);
        add_table_items(v);
        return v;
    }();
    return items;
}

}  // namespace vg::app::reproduce
