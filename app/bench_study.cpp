// pipelens bench [SCENE|all]: the speed/accuracy study (core/study). Prints one
// table per study (method, median/min/max ms, ratio to the peer, error), writes
// the CSV and one chart per study and sweep (SVG and PNG), and with --budget E
// the cheapest method per scene whose error stays within E.
// `bench all` with --csv or --chart adds the degradation sweeps (study/sweeps.h:
// z-fighting onset, shininess 0…10^4, Gouraud with a highlight inside a triangle);
// --sweeps runs only the sweeps (no timed studies), which is quick.
#include <cstdio>
#include <sstream>
#include <iostream>
#include <memory>

#include "bench.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "study/chart.h"
#include "study/study.h"
#include "study/sweeps.h"
#include "util/write_file.h"

namespace pl::cli {

namespace {

using namespace pl::study;

// FILE.svg → FILE-<suffix>.svg (and .png beside it).
std::string withSuffix(const std::string& path, const std::string& suffix, const std::string& ext) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    std::string stem = (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? path : path.substr(0, dot);
    return stem + "-" + suffix + ext;
}

void printStudy(const StudyResult& r) {
    std::printf("\n%s on %s — error: %s; ratios to %s\n", r.study.c_str(), r.scene.c_str(), r.errorName.c_str(),
                r.peer.c_str());
    std::printf("  %-22s %10s %10s %10s %7s %12s %12s %10s %s\n", "method", "median ms", "min ms", "max ms", "ratio",
                "error max", "error mean", "silh. px", "pareto");
    for (const StudyPoint& p : r.points)
        std::printf("  %-22s %10.2f %10.2f %10.2f %7.2f %12.4g %12.4g %10llu %s\n", p.method.name.c_str(),
                    p.time.medianMs, p.time.minMs, p.time.maxMs, p.ratioToPeer, p.errorMax, p.errorMean,
                    (unsigned long long)p.silhouette, p.pareto ? "*" : "");
    for (const std::string& n : r.notes) std::printf("  note: %s\n", n.c_str());
}

void printSweep(const SweepResult& s) {
    std::printf("\nsweep %s on %s — %s against %s\n", s.name.c_str(), s.scene.c_str(), s.errorName.c_str(),
                s.parameterName.c_str());
    for (const SweepResult::Series& series : s.series) {
        std::printf("  %-26s", series.method.c_str());
        for (auto [x, y] : series.points) std::printf(" %g:%.4g", x, y);
        std::printf("\n");
    }
    for (const auto& [label, x] : s.markers) std::printf("  marked: %s (at %g)\n", label.c_str(), x);
    for (const std::string& n : s.notes) std::printf("  note: %s\n", n.c_str());
}

Status writeCsv(const std::string& path, const std::vector<StudyResult>& studies) {
    std::ostringstream out;
    out << "study,scene,method,engine,segments,interpolation,span,precision,subpixel_bits,shading,threads,runs,"
           "median_ms,min_ms,max_ms,peer,ratio_to_peer,error_name,error,error_max,error_mean,pixels_measured,"
           "silhouette_px,pareto\n";
    for (const StudyResult& r : studies)
        for (const StudyPoint& p : r.points) {
            const RenderSettings& s = p.method.settings;
            out << r.study << ',' << r.scene << ',' << p.method.name << ',' << p.method.engine << ','
                << p.method.segments << ',' << interpolationMethodName(s.interpolation) << ',' << s.spanLength << ','
                << precisionName(s.precision) << ',' << s.subpixelBits << ',' << shadingRateName(s.shadingRate) << ','
                << s.threads << ',' << p.time.runs << ',' << p.time.medianMs << ',' << p.time.minMs << ','
                << p.time.maxMs << ',' << r.peer << ',' << p.ratioToPeer << ",\"" << r.errorName << "\"," << p.error
                << ',' << p.errorMax << ',' << p.errorMean << ',' << p.pixelsMeasured << ',' << p.silhouette << ','
                << (p.pareto ? 1 : 0) << '\n';
        }
    return writeWholeFile(path, out.str());
}

Status writeSweepCsv(const std::string& path, const std::vector<SweepResult>& sweeps) {
    std::ostringstream out;
    out << "sweep,scene,series,parameter_name,parameter,error_name,error\n";
    for (const SweepResult& s : sweeps) {
        for (const SweepResult::Series& series : s.series)
            for (auto [x, y] : series.points)
                out << s.name << ',' << s.scene << ",\"" << series.method << "\",\"" << s.parameterName << "\"," << x
                    << ",\"" << s.errorName << "\"," << y << '\n';
        // A marker (the predicted z-fighting onset) is a parameter value without an error.
        for (const auto& [label, x] : s.markers)
            out << s.name << ',' << s.scene << ",\"" << label << "\",\"" << s.parameterName << "\"," << x << ",marker,\n";
    }
    return writeWholeFile(path, out.str());
}

}  // namespace

int runBenchStudy(const Options& o) {
    std::vector<std::string> scenes;
    std::string which = o.positional.empty() ? "all" : o.positional[0];
    if (which == "all") scenes = studyScenes();
    else if (hasReference(which)) scenes = {which};
    else {
        std::cerr << "pipelens bench: " << which
                  << ": the study has an exact reference only for checker-plane and sphere (use one of them or all)\n";
        return 2;
    }

    StudyOptions options;
    options.runs = o.runs > 0 ? o.runs : 5;
    options.width = o.settings.width;
    options.height = o.settings.height;
    options.threads = o.settings.threads;
    std::unique_ptr<GlEngine> gl;
    if (auto made = GlEngine::createHeadless(shaderDir())) {
        gl = std::move(*made);
        options.gl = [&gl](const Scene& scene, const RenderSettings& s, const TraceRequest& r) { return gl->render(scene, s, r); };
        std::printf("GL engine: %s\n", gl->rendererName().c_str());
    } else {
        std::cerr << "pipelens bench: no GL engine (" << made.error().message() << "): GL points left out\n";
    }
    std::printf("frame %dx%d, model threads %d (0 = one per core), %d timed runs after one warm-up, same process\n",
                options.width, options.height, options.threads, options.runs);

    std::vector<StudyResult> studies;
    std::vector<SweepResult> sweeps;
    for (const std::string& scene : scenes) {
        if (!o.sweeps) {
            auto r = runStudies(scene, options);
            if (!r) {
                std::cerr << "pipelens bench: " << r.error().message() << "\n";
                return 1;
            }
            for (const StudyResult& s : *r) printStudy(s);
            studies.insert(studies.end(), r->begin(), r->end());
        }
        if (o.sweeps || !o.chart.empty() || !o.csv.empty()) {
            auto w = runSweeps(scene, options);
            if (!w) {
                std::cerr << "pipelens bench: " << w.error().message() << "\n";
                return 1;
            }
            for (const SweepResult& s : *w) printSweep(s);
            sweeps.insert(sweeps.end(), w->begin(), w->end());
        }
    }
    // The sweeps that belong to no study scene: their own small frames (64×64, 160×120).
    if (which == "all" && (o.sweeps || !o.chart.empty() || !o.csv.empty())) {
        auto w = runDegradationSweeps(options);
        if (!w) {
            std::cerr << "pipelens bench: " << w.error().message() << "\n";
            return 1;
        }
        for (const SweepResult& s : *w) printSweep(s);
        sweeps.insert(sweeps.end(), w->begin(), w->end());
    }

    if (o.budget && !o.sweeps) {
        std::printf("\nbudget %g (texels of 256 for checker-plane, 1/255 steps for sphere):\n", *o.budget);
        std::vector<std::string> budgetScenes;
        for (const StudyResult& r : studies)
            if (r.study == mainStudyOf(r.scene)) budgetScenes.push_back(r.scene);
        for (const std::string& scene : budgetScenes) {
            BudgetChoice c = cheapestWithin(studies, scene, *o.budget);
            if (c.choice)
                std::printf("  %-14s %-20s %.2f ms, %s %.4g\n", scene.c_str(), c.choice->method.name.c_str(),
                            c.choice->time.medianMs, c.errorName.c_str(), c.choice->error);
            else
                std::printf("  %-14s no model method has %s within %g\n", scene.c_str(), c.errorName.c_str(), *o.budget);
        }
    }

    // A file that cannot be written is an error (exit 1); the files beside it
    // (FILE-sweeps.csv, FILE-<study>.svg) are then not attempted, so a bad
    // path gives one message, not a dozen stray files.
    int status = 0;
    auto report = [&](const Status& s, const std::string& what) {
        if (!s) {
            std::cerr << "pipelens bench: " << s.error->message() << "\n";
            status = 1;
            return false;
        }
        std::printf("wrote %s\n", what.c_str());
        return true;
    };
    if (!o.csv.empty()) {
        bool ok = o.sweeps || report(writeCsv(o.csv, studies), o.csv);
        const std::string sweepCsv = withSuffix(o.csv, "sweeps", ".csv");
        if (ok && !sweeps.empty()) report(writeSweepCsv(sweepCsv, sweeps), sweepCsv);
    }
    if (!o.chart.empty()) {
        // FILE itself: the first chart (the first scene's first study, or with
        // --sweeps the first sweep), in FILE's format (.png, else SVG); every
        // chart is also FILE-<study>.svg/.png beside it.
        bool ok = true;
        if (!studies.empty())
            ok = report(writeChart(studyChart(studies.front()), o.chart),
                        o.chart + " (" + studies.front().study + "-" + studies.front().scene + ")");
        else if (!sweeps.empty())
            ok = report(writeChart(sweepChart(sweeps.front()), o.chart),
                        o.chart + " (sweep-" + sweeps.front().name + "-" + sweeps.front().scene + ")");
        for (const StudyResult& r : studies) {
            std::string tag = r.study + "-" + r.scene;
            for (const char* ext : {".svg", ".png"})
                if (ok) ok = report(writeChart(studyChart(r), withSuffix(o.chart, tag, ext)), withSuffix(o.chart, tag, ext));
        }
        for (const SweepResult& s : sweeps) {
            std::string tag = "sweep-" + s.name + "-" + s.scene;
            for (const char* ext : {".svg", ".png"})
                if (ok) ok = report(writeChart(sweepChart(s), withSuffix(o.chart, tag, ext)), withSuffix(o.chart, tag, ext));
        }
    }
    return status;
}

}  // namespace pl::cli
