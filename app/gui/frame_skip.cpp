#include "gui/frame_skip.h"

#include <cmath>
#include <cstring>

namespace pl::gui {

namespace {
// FNV-1a over 8-byte words (then the tail bytes): fast enough for a frame's
// ~1 MB of vertices (well under a millisecond), and any changed byte changes it.
struct Digest {
    uint64_t h = 1469598103934665603ull;
    void word(uint64_t w) { h = (h ^ w) * 1099511628211ull; }
    void bytes(const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        size_t i = 0;
        for (; i + 8 <= n; i += 8) {
            uint64_t w;
            std::memcpy(&w, b + i, 8);
            word(w);
        }
        for (; i < n; ++i) word(b[i]);
        word(n);
    }
    void f(float v) { bytes(&v, sizeof v); }
};
}  // namespace

DrawStats drawStatsOf(const ImDrawData& data) {
    DrawStats s;
    s.lists = data.CmdListsCount;
    s.vertices = data.TotalVtxCount;
    s.indices = data.TotalIdxCount;
    ImTextureID lastTexture = nullptr;
    ImVec4 lastClip(-1, -1, -1, -1);
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList* list = data.CmdLists[l];
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            if (cmd.UserCallback) continue;
            ++s.commands;
            if (s.commands == 1 || cmd.TextureId != lastTexture) ++s.textureChanges;
            lastTexture = cmd.TextureId;
            const ImVec4& c = cmd.ClipRect;
            if (c.x != lastClip.x || c.y != lastClip.y || c.z != lastClip.z || c.w != lastClip.w) ++s.clipChanges;
            lastClip = c;
            // The triangles' own areas (not clipped: an upper bound of what is blended).
            for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
                const ImDrawIdx* idx = list->IdxBuffer.Data + cmd.IdxOffset + i;
                const ImVec2& a = list->VtxBuffer[int(cmd.VtxOffset + idx[0])].pos;
                const ImVec2& b = list->VtxBuffer[int(cmd.VtxOffset + idx[1])].pos;
                const ImVec2& d = list->VtxBuffer[int(cmd.VtxOffset + idx[2])].pos;
                s.pixelsCovered += 0.5 * std::fabs((b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y));
            }
        }
    }
    return s;
}

uint64_t drawDigest(const ImDrawData& data, uint64_t textureUploads) {
    Digest d;
    d.word(textureUploads);
    d.f(data.DisplayPos.x);
    d.f(data.DisplayPos.y);
    d.f(data.DisplaySize.x);
    d.f(data.DisplaySize.y);
    d.f(data.FramebufferScale.x);
    d.f(data.FramebufferScale.y);
    d.word(uint64_t(data.CmdListsCount));
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList* list = data.CmdLists[l];
        d.bytes(list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
        d.bytes(list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list->CmdBuffer) {
            d.f(cmd.ClipRect.x);
            d.f(cmd.ClipRect.y);
            d.f(cmd.ClipRect.z);
            d.f(cmd.ClipRect.w);
            d.word(uint64_t(intptr_t(cmd.TextureId)));
            d.word(cmd.VtxOffset);
            d.word(cmd.IdxOffset);
            d.word(cmd.ElemCount);
            d.word(uint64_t(reinterpret_cast<uintptr_t>(cmd.UserCallback)));
        }
    }
    return d.h;
}

}  // namespace pl::gui
