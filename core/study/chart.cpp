#include "study/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <stb_easy_font.h>

#include "util/png.h"
#include "util/write_file.h"

namespace pl::study {

namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
const uint8_t kRgb[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
                           {255, 127, 14}, {23, 190, 207}, {140, 86, 75}, {227, 119, 194}};

std::string fmt(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

// The plot area's mapping from data to canvas coordinates (y down), shared by
// the SVG and the PNG so the two pictures agree.
struct Frame2 {
    double x0, x1, y0, y1;  // data range (log10 where the axis is log)
    bool logX, logY;
    double floorY;          // where a 0 on a log axis is drawn
    int left = 80, right = 20, top = 40, bottom = 60, width, height;
    double tx(double x) const {
        double v = logX ? std::log10(std::max(x, 1e-300)) : x;
        return left + (v - x0) / (x1 - x0) * (width - left - right);
    }
    double ty(double y) const {
        double v = logY ? std::log10(std::max(y, floorY)) : y;
        return height - bottom - (v - y0) / (y1 - y0) * (height - top - bottom);
    }
};

Frame2 layout(const Chart& c, int width, int height, bool& hasZero) {
    double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY, minPos = INFINITY;
    hasZero = false;
    for (const ChartSeries& s : c.series)
        for (auto [x, y] : s.points) {
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            minX = std::min(minX, x); maxX = std::max(maxX, x);
            minY = std::min(minY, y); maxY = std::max(maxY, y);
            if (y > 0) minPos = std::min(minPos, y);
            if (y <= 0) hasZero = true;
        }
    if (!std::isfinite(minX)) { minX = 1; maxX = 10; minY = 1; maxY = 10; minPos = 1; }
    Frame2 f{};
    f.logX = c.logX && minX > 0;
    f.logY = c.logY;
    f.width = width;
    f.height = height;
    f.floorY = std::isfinite(minPos) ? minPos / 10.0 : 1e-3;
    auto lx = [&](double v) { return f.logX ? std::log10(v) : v; };
    f.x0 = lx(minX); f.x1 = lx(maxX);
    if (f.logY) { f.y0 = std::floor(std::log10(hasZero ? f.floorY : minPos)); f.y1 = std::ceil(std::log10(std::max(maxY, f.floorY * 10))); }
    else { f.y0 = std::min(0.0, minY); f.y1 = maxY; }
    double padX = (f.x1 - f.x0) * 0.08 + (f.x1 == f.x0 ? 0.5 : 0.0);
    f.x0 -= padX; f.x1 += padX;
    if (f.y1 <= f.y0) f.y1 = f.y0 + 1;
    return f;
}

// Tick values: decades on a log axis, five steps on a linear one.
std::vector<double> ticks(double a, double b, bool log) {
    std::vector<double> t;
    if (log) {
        for (double e = std::ceil(a); e <= std::floor(b) + 1e-9; ++e) t.push_back(std::pow(10.0, e));
        if (t.size() < 2) { t.push_back(std::pow(10.0, a)); t.push_back(std::pow(10.0, b)); }
    } else {
        for (int i = 0; i <= 5; ++i) t.push_back(a + (b - a) * i / 5.0);
    }
    return t;
}

// stb_easy_font draws ASCII 32..126 only: anything else (UTF-8 bytes) becomes '-'.
std::string printable(const std::string& s) {
    std::string o;
    for (size_t i = 0; i < s.size(); ++i) {
        unsigned char ch = static_cast<unsigned char>(s[i]);
        if (ch >= 32 && ch < 127) o += char(ch);
        else if ((ch & 0xC0) != 0x80) o += '-';  // one '-' per UTF-8 character
    }
    return o;
}

// A tiny RGBA canvas, y down.
struct Canvas {
    int w, h;
    std::vector<uint8_t> px;
    Canvas(int w_, int h_) : w(w_), h(h_), px(size_t(w_) * h_ * 4, 255) {}
    void put(int x, int y, const uint8_t* c, double a = 1.0) {
        if (x < 0 || y < 0 || x >= w || y >= h) return;
        uint8_t* p = &px[(size_t(y) * w + x) * 4];
        for (int k = 0; k < 3; ++k) p[k] = uint8_t(std::lround(p[k] * (1 - a) + c[k] * a));
    }
    void rect(double x0, double y0, double x1, double y1, const uint8_t* c) {
        for (int y = int(std::floor(y0)); y < int(std::ceil(y1)); ++y)
            for (int x = int(std::floor(x0)); x < int(std::ceil(x1)); ++x) put(x, y, c);
    }
    // A line of the given width: every pixel whose centre is within width/2 of the segment.
    void line(double x0, double y0, double x1, double y1, const uint8_t* c, double width = 1.5) {
        double r = width / 2, dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
        for (int y = int(std::min(y0, y1) - r - 1); y <= int(std::max(y0, y1) + r + 1); ++y)
            for (int x = int(std::min(x0, x1) - r - 1); x <= int(std::max(x0, x1) + r + 1); ++x) {
                double px_ = x + 0.5 - x0, py_ = y + 0.5 - y0;
                double t = len2 > 0 ? std::clamp((px_ * dx + py_ * dy) / len2, 0.0, 1.0) : 0.0;
                double d = std::hypot(px_ - t * dx, py_ - t * dy);
                if (d <= r + 0.5) put(x, y, c, std::clamp(r + 0.5 - d, 0.0, 1.0));
            }
    }
    void disc(double cx, double cy, double r, const uint8_t* c, bool ring = false) {
        for (int y = int(cy - r - 2); y <= int(cy + r + 2); ++y)
            for (int x = int(cx - r - 2); x <= int(cx + r + 2); ++x) {
                double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
                double a = ring ? std::clamp(1.0 - std::abs(d - r), 0.0, 1.0) : std::clamp(r + 0.5 - d, 0.0, 1.0);
                if (a > 0) put(x, y, c, a);
            }
    }
    // stb_easy_font quads, scaled.
    void text(double x, double y, const std::string& s, const uint8_t* c, double scale = 1.0) {
        static char buffer[60000];
        unsigned char colour[4] = {c[0], c[1], c[2], 255};
        std::string ascii = printable(s);
        int quads = stb_easy_font_print(0, 0, const_cast<char*>(ascii.c_str()), colour, buffer, sizeof buffer);
        const float* v = reinterpret_cast<const float*>(buffer);
        for (int q = 0; q < quads; ++q) {
            const float* a = v + q * 16;  // 4 vertices × (x, y, z, colour)
            rect(x + a[0] * scale, y + a[1] * scale, x + a[8] * scale, y + a[9] * scale, c);
        }
    }
    double textWidth(const std::string& s, double scale = 1.0) {
        std::string ascii = printable(s);
        return stb_easy_font_width(const_cast<char*>(ascii.c_str())) * scale;
    }
};

std::string esc(const std::string& s) {
    std::string o;
    for (char ch : s) {
        if (ch == '<') o += "&lt;";
        else if (ch == '>') o += "&gt;";
        else if (ch == '&') o += "&amp;";
        else o += ch;
    }
    return o;
}

}  // namespace

Chart studyChart(const StudyResult& r) {
    Chart c;
    c.title = r.study + " — " + r.scene + " (ratios to " + r.peer + ")";
    c.xLabel = "time per frame, median (ms)";
    c.yLabel = r.errorName;
    ChartSeries model{"model", {}, {}, {}, false}, gl{"gl (llvmpipe)", {}, {}, {}, false},
        front{"Pareto front", {}, {}, {}, true};
    std::vector<const StudyPoint*> onFront;
    for (const StudyPoint& p : r.points) {
        ChartSeries& s = p.method.engine == "gl" ? gl : model;
        s.points.push_back({p.time.medianMs, p.error});
        s.labels.push_back(p.method.name);
        s.highlighted.push_back(p.pareto);
        if (p.pareto) onFront.push_back(&p);
    }
    std::sort(onFront.begin(), onFront.end(),
              [](const StudyPoint* a, const StudyPoint* b) { return a->time.medianMs < b->time.medianMs; });
    for (const StudyPoint* p : onFront) front.points.push_back({p->time.medianMs, p->error});
    c.series = {front, model, gl};
    c.notes = r.notes;
    return c;
}

Chart sweepChart(const SweepResult& s) {
    Chart c;
    c.title = s.name + " — " + s.scene;
    c.xLabel = s.parameterName;
    c.yLabel = s.errorName;
    c.logX = s.logParameter;
    c.logY = s.logError;
    c.notes = s.notes;
    double yMin = INFINITY, yMax = -INFINITY;
    for (const SweepResult::Series& series : s.series) {
        ChartSeries cs{series.method, {}, {}, {}, true};
        for (auto [x, y] : series.points) {
            // A parameter of 0 (α = 0) has no place on a log axis: say its value instead
            // of switching the whole axis to linear.
            if (s.logParameter && x <= 0) {
                c.notes.push_back(series.method + " at " + s.parameterName + " = " + fmt(x) + ": " + fmt(y));
                continue;
            }
            cs.points.push_back({x, y});
            if (std::isfinite(y) && (!s.logError || y > 0)) yMin = std::min(yMin, y), yMax = std::max(yMax, y);
        }
        c.series.push_back(std::move(cs));
    }
    // A marker is a two-point line over the data's error range.
    if (std::isfinite(yMin))
        for (const auto& [label, x] : s.markers) c.series.push_back({label, {{x, yMin}, {x, yMax}}, {}, {}, true});
    return c;
}

std::string chartSvg(const Chart& c) {
    const int W = 800, H = 520;
    bool hasZero = false;
    Frame2 f = layout(c, W, H, hasZero);
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << esc(c.title) << "</text>\n";
    // Axes and ticks.
    o << "<rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << W - f.left - f.right << "\" height=\""
      << H - f.top - f.bottom << "\" fill=\"none\" stroke=\"#444\"/>\n";
    for (double t : ticks(f.x0, f.x1, f.logX)) {
        double x = f.tx(t);
        if (x < f.left - 0.5 || x > W - f.right + 0.5) continue;
        o << "<line x1=\"" << x << "\" y1=\"" << f.top << "\" x2=\"" << x << "\" y2=\"" << H - f.bottom
          << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << H - f.bottom + 15 << "\" text-anchor=\"middle\">"
          << fmt(t) << "</text>\n";
    }
    for (double t : ticks(f.y0, f.y1, f.logY)) {
        double y = f.ty(t);
        o << "<line x1=\"" << f.left << "\" y1=\"" << y << "\" x2=\"" << W - f.right << "\" y2=\"" << y
          << "\" stroke=\"#ddd\"/><text x=\"" << f.left - 5 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << fmt(t)
          << "</text>\n";
    }
    o << "<text x=\"" << (f.left + W - f.right) / 2 << "\" y=\"" << H - 25 << "\" text-anchor=\"middle\">"
      << esc(c.xLabel) << "</text>\n";
    o << "<text transform=\"translate(16," << (f.top + H - f.bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << esc(c.yLabel) << (f.logY ? " (log)" : "") << "</text>\n";
    // Series.
    for (size_t si = 0; si < c.series.size(); ++si) {
        const ChartSeries& s = c.series[si];
        const char* colour = kColours[si % 8];
        if (s.joined && s.points.size() > 1) {
            o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
            for (auto [x, y] : s.points) o << f.tx(x) << "," << f.ty(y) << " ";
            o << "\"/>\n";
        }
        for (size_t i = 0; i < s.points.size(); ++i) {
            double x = f.tx(s.points[i].first), y = f.ty(s.points[i].second);
            o << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"3.5\" fill=\"" << colour << "\"/>\n";
            if (i < s.highlighted.size() && s.highlighted[i])
                o << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"7\" fill=\"none\" stroke=\"black\"/>\n";
            if (i < s.labels.size())
                o << "<text x=\"" << x + 6 << "\" y=\"" << y - 6 << "\">" << esc(s.labels[i]) << "</text>\n";
        }
        o << "<circle cx=\"" << f.left + 12 << "\" cy=\"" << f.top + 14 + 15 * si << "\" r=\"4\" fill=\"" << colour
          << "\"/><text x=\"" << f.left + 22 << "\" y=\"" << f.top + 18 + 15 * si << "\">" << esc(s.name) << "</text>\n";
    }
    std::vector<std::string> notes = c.notes;
    if (hasZero && f.logY) notes.push_back("an error of 0 is drawn at " + fmt(f.floorY));
    for (size_t i = 0; i < notes.size(); ++i)
        o << "<text x=\"" << f.left << "\" y=\"" << H - 8 - 13 * (notes.size() - 1 - i) << "\" font-size=\"10\" fill=\"#555\">"
          << esc(notes[i]) << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

std::vector<uint8_t> chartPixels(const Chart& c, int W, int H) {
    bool hasZero = false;
    Frame2 f = layout(c, W, H, hasZero);
    Canvas cv(W, H);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {220, 220, 220}, grey[3] = {90, 90, 90}, black[3] = {0, 0, 0};
    cv.text(W / 2 - cv.textWidth(c.title, 1.5) / 2, 10, c.title, ink, 1.5);
    for (double t : ticks(f.x0, f.x1, f.logX)) {
        double x = f.tx(t);
        if (x < f.left - 0.5 || x > W - f.right + 0.5) continue;
        cv.line(x, f.top, x, H - f.bottom, grid, 1.0);
        cv.text(x - cv.textWidth(fmt(t)) / 2, H - f.bottom + 6, fmt(t), ink);
    }
    for (double t : ticks(f.y0, f.y1, f.logY)) {
        double y = f.ty(t);
        cv.line(f.left, y, W - f.right, y, grid, 1.0);
        cv.text(f.left - 6 - cv.textWidth(fmt(t)), y - 3, fmt(t), ink);
    }
    cv.line(f.left, f.top, W - f.right, f.top, ink, 1.0);
    cv.line(f.left, H - f.bottom, W - f.right, H - f.bottom, ink, 1.0);
    cv.line(f.left, f.top, f.left, H - f.bottom, ink, 1.0);
    cv.line(W - f.right, f.top, W - f.right, H - f.bottom, ink, 1.0);
    cv.text((f.left + W - f.right) / 2 - cv.textWidth(c.xLabel) / 2, H - f.bottom + 22, c.xLabel, ink);
    cv.text(4, f.top - 14, c.yLabel + (f.logY ? " (log)" : ""), ink);
    for (size_t si = 0; si < c.series.size(); ++si) {
        const ChartSeries& s = c.series[si];
        const uint8_t* col = kRgb[si % 8];
        if (s.joined)
            for (size_t i = 1; i < s.points.size(); ++i)
                cv.line(f.tx(s.points[i - 1].first), f.ty(s.points[i - 1].second), f.tx(s.points[i].first),
                        f.ty(s.points[i].second), col, 1.5);
        for (size_t i = 0; i < s.points.size(); ++i) {
            double x = f.tx(s.points[i].first), y = f.ty(s.points[i].second);
            cv.disc(x, y, 3.5, col);
            if (i < s.highlighted.size() && s.highlighted[i]) cv.disc(x, y, 7, black, true);
            if (i < s.labels.size()) cv.text(x + 6, y - 12, s.labels[i], grey);
        }
        cv.disc(f.left + 12, f.top + 12 + 14 * si, 4, col);
        cv.text(f.left + 22, f.top + 8 + 14 * si, s.name, ink);
    }
    std::vector<std::string> notes = c.notes;
    if (hasZero && f.logY) notes.push_back("an error of 0 is drawn at " + fmt(f.floorY));
    for (size_t i = 0; i < notes.size(); ++i)
        cv.text(f.left, H - 12 - 11.0 * (notes.size() - 1 - i), notes[i], grey);
    // Row 0 at the bottom, as the PNG writer expects.
    std::vector<uint8_t> bottomUp(cv.px.size());
    const size_t stride = size_t(W) * 4;
    for (int y = 0; y < H; ++y) std::copy_n(&cv.px[size_t(H - 1 - y) * stride], stride, &bottomUp[size_t(y) * stride]);
    return bottomUp;
}

Status writeChart(const Chart& chart, const std::string& path) {
    bool png = path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0;
    if (png) {
        const int W = 900, H = 580;
        return writePngBottomUp(path, W, H, chartPixels(chart, W, H));
    }
    return writeWholeFile(path, chartSvg(chart));
}

}  // namespace pl::study
