// The binary-mixture figures of section IV (Figs. 11-17): their studies, plots and claims.
#include "app/reproduce/plot_helpers.hpp"
#include "app/reproduce/registry.hpp"

namespace vg::app::reproduce {

void add_mixture_items(std::vector<Item>&) {}

}  // namespace vg::app::reproduce
