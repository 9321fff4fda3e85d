// Input → changed picture in a real window (issue 13 item 1, "measured from
// input to the changed picture on screen"): sends one input to the X server with
// XTest, polling a 48×12 screen rectangle with XGetImage (while the input is
// sent and after) for pixels that differ from before the input. Built and run by bench/window_latency.sh under
// Xvfb; not part of the CMake build (it needs only Xlib and libXtst).
//
//   window_latency drag X Y DX  WATCH_X WATCH_Y   press at (X, Y), move DX pixels right in
//                                                 10 steps 16 ms apart, release
//   window_latency jump X Y DX  WATCH_X WATCH_Y   press at (X, Y), wait 150 ms, move DX pixels
//                                                 in one event, hold 300 ms, release: one value
//                                                 change, timed from the move (a drag's small steps
//                                                 may each change the watched pixels too little to see)
//   window_latency click X Y    WATCH_X WATCH_Y   click (left button) at (X, Y)
//   window_latency key KEYSYM   WATCH_X WATCH_Y   press and release a key (e.g. bracketright)
//
// Prints: first_change_ms (from the first event to the first changed poll) and
// last_change_ms (from the last event that changes a value — a drag's or jump's
// last move, a click's release, the key — to the last change seen before the
// rectangle stays still for 1 s), each to the nearest poll (~1 ms).
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

// libXtst's entry points (its header, X11/extensions/XTest.h, is not installed here).
extern "C" int XTestFakeMotionEvent(Display*, int screen, int x, int y, unsigned long delay);
extern "C" int XTestFakeButtonEvent(Display*, unsigned int button, Bool isPress, unsigned long delay);
extern "C" int XTestFakeKeyEvent(Display*, unsigned int keycode, Bool isPress, unsigned long delay);

namespace {

using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

constexpr int kWatchW = 48, kWatchH = 12;  // the watched rectangle from (WATCH_X, WATCH_Y)

std::vector<unsigned long> grab(Display* d, int x, int y) {
    XImage* image = XGetImage(d, DefaultRootWindow(d), x, y, kWatchW, kWatchH, AllPlanes, ZPixmap);
    std::vector<unsigned long> pixels;
    if (!image) return pixels;
    for (int j = 0; j < kWatchH; ++j)
        for (int i = 0; i < kWatchW; ++i) pixels.push_back(XGetPixel(image, i, j));
    XDestroyImage(image);
    return pixels;
}

int usage() {
    std::fprintf(stderr, "usage: window_latency drag X Y DX WX WY | jump X Y DX WX WY | click X Y WX WY | key KEYSYM WX WY\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    const std::string what = argv[1];
    const int need = what == "drag" || what == "jump" ? 7 : what == "click" ? 6 : what == "key" ? 5 : 0;
    if (need == 0 || argc != need) return usage();
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        std::fprintf(stderr, "window_latency: cannot open display %s\n", std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "(unset)");
        return 1;
    }
    const int wx = std::atoi(argv[argc - 2]), wy = std::atoi(argv[argc - 1]);
    const int screen = DefaultScreen(d);

    if (what != "key") {  // the pointer goes to the start first, and the window settles
        XTestFakeMotionEvent(d, screen, std::atoi(argv[2]), std::atoi(argv[3]), 0);
        XSync(d, False);
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
    }
    std::vector<unsigned long> before = grab(d, wx, wy);

    // The screen is polled (every ~1 ms) while the input is sent as well as after
    // it: a drag's picture may change before its last event.
    Clock::time_point first, last, lastChangeAt;
    bool started = false, changed = false;
    double firstChange = -1;
    std::vector<unsigned long> previous = before;
    Clock::time_point lastSeen = Clock::now();
    auto poll = [&] {
        const std::vector<unsigned long> now = grab(d, wx, wy);
        const Clock::time_point t = Clock::now();
        if (started && firstChange < 0 && now != before) firstChange = msBetween(first, t);
        if (now != previous) {
            lastChangeAt = t;
            changed = true;
            lastSeen = t;
            previous = now;
        }
    };
    auto watchFor = [&](int ms) {
        const Clock::time_point until = Clock::now() + std::chrono::milliseconds(ms);
        while (Clock::now() < until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            poll();
        }
    };
    auto begin = [&] {
        first = Clock::now();
        started = true;
    };
    if (what == "drag") {
        const int x = std::atoi(argv[2]), y = std::atoi(argv[3]), dx = std::atoi(argv[4]);
        XTestFakeButtonEvent(d, 1, True, 0);
        XSync(d, False);
        begin();
        for (int k = 1; k <= 10; ++k) {
            watchFor(16);
            XTestFakeMotionEvent(d, screen, x + dx * k / 10, y, 0);
            XSync(d, False);
            last = Clock::now();  // the last value change is the last move; the release adds none
        }
        XTestFakeButtonEvent(d, 1, False, 0);
        XSync(d, False);
    } else if (what == "jump") {
        const int x = std::atoi(argv[2]), y = std::atoi(argv[3]), dx = std::atoi(argv[4]);
        XTestFakeButtonEvent(d, 1, True, 0);
        XSync(d, False);
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        before = previous = grab(d, wx, wy);  // what the press itself showed
        XTestFakeMotionEvent(d, screen, x + dx, y, 0);
        XSync(d, False);
        begin();
        last = first;
        watchFor(300);
        XTestFakeButtonEvent(d, 1, False, 0);
        XSync(d, False);
    } else if (what == "click") {
        XTestFakeButtonEvent(d, 1, True, 0);
        XSync(d, False);
        begin();
        XTestFakeButtonEvent(d, 1, False, 0);
        XSync(d, False);
        last = Clock::now();
    } else {
        const KeySym sym = XStringToKeysym(argv[2]);
        const unsigned code = sym == NoSymbol ? 0 : XKeysymToKeycode(d, sym);
        if (code == 0) {
            std::fprintf(stderr, "window_latency: no key %s\n", argv[2]);
            return 1;
        }
        XTestFakeKeyEvent(d, code, True, 0);
        XSync(d, False);
        begin();
        XTestFakeKeyEvent(d, code, False, 0);
        XSync(d, False);
        last = Clock::now();
    }

    // Then until the rectangle has been still for 1 s (or 10 s in all).
    while (msBetween(lastSeen, Clock::now()) < 1000 && msBetween(first, Clock::now()) < 10000) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        poll();
    }
    const double lastChange = changed ? msBetween(last, lastChangeAt) : -1;
    if (std::getenv("WINDOW_LATENCY_STAMPS")) {  // CLOCK_MONOTONIC ms, as pipelens' PIPELENS_LATENCY_LOG
        auto stamp = [](Clock::time_point t) {
            timespec now{};
            clock_gettime(CLOCK_MONOTONIC, &now);
            return double(now.tv_sec) * 1e3 + double(now.tv_nsec) / 1e6 - msBetween(t, Clock::now());
        };
        std::fprintf(stderr, "window_latency: input at %.3f, last input at %.3f, first change at %.3f, last change at %.3f\n",
                     stamp(first), stamp(last), stamp(first) + firstChange, stamp(last) + lastChange);
    }
    std::printf("%s first_change_ms=%.1f last_change_ms=%.1f%s\n", what.c_str(), firstChange, lastChange,
                firstChange < 0 ? " (no change seen)" : "");
    XCloseDisplay(d);
    return firstChange < 0 ? 3 : 0;
}
