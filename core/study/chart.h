// Charts of the study, as SVG (text) and PNG (drawn here with a tiny plotter:
// lines, discs and stb_easy_font's bitmap text, written by stb_image_write).
//   study chart: error (log) against time per frame (log), one disc per method,
//                the Pareto front joined and ringed;
//   sweep chart: error (log) against the driving parameter, one line per method.
// An error of 0 cannot sit on a log axis: it is drawn on the axis floor and the
// chart says so.
#pragma once
#include <string>
#include <vector>

#include "study/study.h"
#include "util/error.h"

namespace pl::study {

struct ChartSeries {
    std::string name;
    std::vector<std::pair<double, double>> points;  // (x, y)
    std::vector<std::string> labels;                // one per point, or empty
    std::vector<bool> highlighted;                  // ringed (Pareto), or empty
    bool joined = false;                            // draw a line through the points
};

struct Chart {
    std::string title, xLabel, yLabel;
    bool logX = true, logY = true;
    std::vector<ChartSeries> series;
    std::vector<std::string> notes;
};

Chart studyChart(const StudyResult& result);
Chart sweepChart(const SweepResult& sweep);

std::string chartSvg(const Chart& chart);
// RGBA8, row 0 at the bottom (as Frame and writePngBottomUp).
std::vector<uint8_t> chartPixels(const Chart& chart, int width, int height);

// Writes `path` as SVG, or as PNG when it ends in .png.
Status writeChart(const Chart& chart, const std::string& path);

}  // namespace pl::study
