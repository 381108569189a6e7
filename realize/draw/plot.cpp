// plotComparison through cairo: SVG, PNG or PDF surfaces, drawn the same way.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "lfrc/cas/error.hpp"
#include "lfrc/realize/draw/draw.hpp"
#include "lfrc/realize/export/blocks.hpp"
#include "lfrc/realize/export/escape.hpp"
#include "lfrc/realize/export/output_file.hpp"

namespace lfrc::realize {

namespace {

struct Colour {
    double r, g, b;
};
// Parameter colours (Tableau 10), repeated beyond ten parameters.
constexpr Colour kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                               {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                               {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

struct Bars {
    std::string label;
    std::vector<long> order, minimized;  // per parameter
};

long total(const std::vector<long>& sizes) {
    long t = 0;
    for (long x : sizes) t += x;
    return t;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double angle = 0,
          bool alignRight = false) {
    cairo_save(cr);
    cairo_set_font_size(cr, size);
    cairo_text_extents_t extents;
    const std::string shown = drawableText(s);
    cairo_text_extents(cr, shown.c_str(), &extents);
    cairo_move_to(cr, x, y);
    cairo_rotate(cr, angle);
    if (alignRight) cairo_rel_move_to(cr, -extents.x_advance, 0);
    cairo_show_text(cr, shown.c_str());
    cairo_restore(cr);
}

void drawChart(cairo_t* cr, double width, double height, const std::vector<Bars>& bars,
               const std::vector<std::string>& parameters, std::optional<long> bound, const std::string& title) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    const double left = 60, right = 170, top = 40, bottom = 95;
    const double plotW = width - left - right, plotH = height - top - bottom;
    long highest = bound.value_or(0);
    for (const auto& b : bars) highest = std::max({highest, total(b.order), total(b.minimized)});
    highest = std::max(highest, 1L);
    // A round axis limit with ticks of 1, 2 or 5 times a power of ten.
    const double raw = highest / 5.0, power = std::pow(10, std::floor(std::log10(raw)));
    const double tick = raw / power <= 1   ? power
                        : raw / power <= 2 ? 2 * power
                        : raw / power <= 5 ? 5 * power
                                           : 10 * power;
    const double limit = std::ceil(highest / tick) * tick;
    auto y = [&](double v) { return top + plotH * (1 - v / limit); };
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, left, 24, title, 15);
    cairo_set_line_width(cr, 1);
    for (double v = 0; v <= limit + 1e-9; v += tick) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, left, y(v));
        cairo_line_to(cr, left + plotW, y(v));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, left - 6, y(v) + 4, std::to_string(static_cast<long>(v)), 11, 0, true);
    }
    text(cr, 16, top + plotH / 2 + 20, "order", 12, -M_PI / 2);
    const double slot = plotW / std::max<std::size_t>(bars.size(), 1), barW = slot * 0.36;
    for (std::size_t k = 0; k < bars.size(); ++k) {
        const double x0 = left + k * slot + slot * 0.1;
        for (int which = 0; which < 2; ++which) {
            const auto& sizes = which == 0 ? bars[k].order : bars[k].minimized;
            const double x = x0 + which * (barW + slot * 0.04);
            double at = 0;
            for (std::size_t p = 0; p < sizes.size(); ++p) {
                if (sizes[p] == 0) continue;
                const Colour c = kPalette[p % std::size(kPalette)];
                // The minimized bar in the same colours, lighter.
                const double fade = which == 0 ? 0 : 0.45;
                cairo_set_source_rgb(cr, c.r + (1 - c.r) * fade, c.g + (1 - c.g) * fade, c.b + (1 - c.b) * fade);
                cairo_rectangle(cr, x, y(at + sizes[p]), barW, y(at) - y(at + sizes[p]));
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 1, 1, 1);
                cairo_set_line_width(cr, 0.6);
                cairo_stroke(cr);
                at += sizes[p];
            }
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, x + barW / 2 - 6, y(at) - 4, std::to_string(static_cast<long>(at)), 10);
        }
        text(cr, x0 + barW, top + plotH + 12, bars[k].label, 11, M_PI / 4);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, left, top);
    cairo_line_to(cr, left, top + plotH);
    cairo_line_to(cr, left + plotW, top + plotH);
    cairo_stroke(cr);
    if (bound) {
        const double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgb(cr, 0.8, 0, 0);
        cairo_set_line_width(cr, 1.5);
        cairo_move_to(cr, left, y(*bound));
        cairo_line_to(cr, left + plotW, y(*bound));
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        text(cr, left + plotW + 6, y(*bound) + 4, "lower bound " + std::to_string(*bound), 11);
    }
    // Legend: the parameters, then what the two bars of a pair are.
    double ly = top + 30;
    for (std::size_t p = 0; p < parameters.size(); ++p, ly += 18) {
        const Colour c = kPalette[p % std::size(kPalette)];
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_rectangle(cr, left + plotW + 10, ly - 10, 12, 12);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, left + plotW + 28, ly, parameters[p], 11);
    }
    text(cr, left + plotW + 10, ly + 10, "left: order", 11);
    text(cr, left + plotW + 10, ly + 26, "right (lighter): minimized", 11);
}

}  // namespace

void plotComparison(const Comparison& comparison, const cas::Model& given, const std::string& path) {
    const cas::Model& model = comparison.compared(given);
    std::vector<Bars> bars;
    for (std::size_t k = 0; k < comparison.rows.size(); ++k) {
        const auto& row = comparison.rows[k];
        if (!row.verified()) continue;
        bars.push_back({(static_cast<int>(k) == comparison.best ? "* " : "") + row.label(" (th)"),
                        parameterBlockSizes(model, row.result->unminimized),
                        parameterBlockSizes(model, row.result->lfr)});
    }
    std::vector<std::string> names;
    for (const auto& p : model.parameters()) names.push_back(p.name);
    std::optional<long> bound;
    if (comparison.bound) bound = comparison.bound->lowerBound;
    const std::string title = "lfrc compare: " + model.name() + " (normalized; * best)";
    const double width = std::max(700.0, 230.0 + 70.0 * bars.size()), height = 420;
    const auto dot = path.rfind('.');
    const std::string format = dot == std::string::npos ? "" : path.substr(dot + 1);
    // Drawn in memory and written by lfrc (atomically): cairo's own file writing leaves half a file
    // on a full disk.
    std::string bytes;
    const cairo_write_func_t append = [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
    };
    cairo_surface_t* surface = nullptr;
    if (format == "svg") surface = cairo_svg_surface_create_for_stream(append, &bytes, width, height);
    else if (format == "pdf") surface = cairo_pdf_surface_create_for_stream(append, &bytes, width, height);
    else if (format == "png")
        surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width), static_cast<int>(height));
    else throw InputError("--plot '" + path + "': the extension must be .svg, .png or .pdf");
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> owned(surface, cairo_surface_destroy);
    const auto failed = [&] { return InputError("--plot: cairo could not draw '" + path + "'"); };
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) throw failed();
    cairo_t* cr = cairo_create(surface);
    drawChart(cr, width, height, bars, names, bound, title);
    cairo_destroy(cr);
    if (format == "png" && cairo_surface_write_to_png_stream(surface, append, &bytes) != CAIRO_STATUS_SUCCESS)
        throw failed();
    cairo_surface_finish(surface);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) throw failed();
    writeFileAtomically(path, bytes);
}

}  // namespace lfrc::realize
