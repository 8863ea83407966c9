#include "app/reproduce/registry.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace vg::app::reproduce {

const std::vector<Item>& paper_items() {
    static const std::vector<Item> items = [] {
        std::vector<Item> v;
        add_profile_items(v);
        add_mono_items(v);
        add_distribution_items(v);
        add_mixture_items(v);
        add_table_items(v);
        // The paper's order: figures by number, then the tables.
        auto key = [](const Item& it) {
            const bool table = it.id.rfind("table", 0) == 0;
            return std::make_pair(table ? 1 : 0, std::stoi(it.id.substr(table ? 5 : 3)));
        };
        std::stable_sort(v.begin(), v.end(), [&](const Item& a, const Item& b) { return key(a) < key(b); });
        return v;
    }();
    return items;
}

}  // namespace vg::app::reproduce
