// A window-less surface for the UI: an OSMesa GL 4.5 core context drawing into
// a width × height buffer in memory (the scripted --screenshot mode, tests).
// <GL/osmesa.h> stays in the .cpp (it pulls in <GL/gl.h>, which clashes with glad).
#pragma once
#include <memory>
#include <string>

namespace pl::gui {

class OsmesaSurface {
public:
    static std::unique_ptr<OsmesaSurface> create(int width, int height, std::string& error);
    ~OsmesaSurface();  // destroy explicitly before exit (never in static destruction)
    bool makeCurrent();
    static void* (*procLoader())(const char*);
    int width() const { return width_; }
    int height() const { return height_; }

    struct Impl;
private:
    OsmesaSurface() = default;
    std::unique_ptr<Impl> impl_;
    int width_ = 0, height_ = 0;
};

}  // namespace pl::gui
