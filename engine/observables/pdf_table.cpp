#include "engine/observables/pdf_table.hpp"

#include <stdexcept>
#include <utility>

namespace vg::obs {

const Column& PdfTable::at(std::string_view column) const {
    for (const auto& c : columns)
        if (c.name == column) return c;
    throw std::out_of_range("pdf column '" + std::string(column) + "' not in " + name);
}

const Scalar& PdfTable::stat(std::string_view key) const {
    for (const auto& s : stats)
        if (s.name == key) return s;
    throw std::out_of_range("pdf statistic '" + std::string(key) + "' not in " + name);
}

PdfTable pdf_axis(std::string name, std::string x_name, std::string description, const Histogram& h) {
    PdfTable t;
    t.name = std::move(name);
    t.x_name = std::move(x_name);
    t.description = std::move(description);
    for (std::size_t k = 0; k < h.size(); ++k) t.x.push_back(h.center(k));
    return t;
}

Column density_column(const std::string& name, const Histogram& h) {
    Column c{name, {}, {}};
    for (std::size_t k = 0; k < h.size(); ++k) {
        c.value.push_back(h.density(k));
        c.error.push_back(h.density_error(k));
    }
    return c;
}

}  // namespace vg::obs
