// Photos as OpenGL textures for ImGui::Image, re-uploaded only when their pixels change.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace contour::tablet {

class TextureCache {
public:
    TextureCache() = default;
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;
    ~TextureCache();
    // The texture of `key` at `generation`, uploading rgba (width x height x 4) if it is new.
    ImTextureID get(const std::string& key, uint64_t generation, int width, int height, const std::vector<uint8_t>& rgba);

private:
    struct Entry {
        unsigned texture = 0;
        uint64_t generation = 0;
    };
    std::map<std::string, Entry> entries_;
};

}  // namespace contour::tablet
