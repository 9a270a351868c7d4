#include "gl_texture.hpp"

#include <GL/gl.h>

namespace contour::tablet {

TextureCache::~TextureCache()
{
    for (auto& [key, entry] : entries_) glDeleteTextures(1, &entry.texture);
}

ImTextureID TextureCache::get(const std::string& key, uint64_t generation, int width, int height,
                              const std::vector<uint8_t>& rgba)
{
    Entry& entry = entries_[key];
    if (entry.texture != 0 && entry.generation == generation) return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(entry.texture));
    if (entry.texture == 0) glGenTextures(1, &entry.texture);
    glBindTexture(GL_TEXTURE_2D, entry.texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    entry.generation = generation;
    return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(entry.texture));
}

}  // namespace contour::tablet
