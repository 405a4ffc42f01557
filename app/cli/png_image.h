#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dexplan::cli {

/// An 8-bit RGB image with a few drawing helpers, written as PNG without external libraries.
class RgbImage {
public:
    RgbImage(int width, int height, std::uint32_t background = 0xffffff);
    int width() const { return m_width; }
    int height() const { return m_height; }
    void set(int x, int y, std::uint32_t rgb);
    std::uint32_t at(int x, int y) const;
    void fillRect(int x, int y, int w, int h, std::uint32_t rgb);
    void rect(int x, int y, int w, int h, std::uint32_t rgb);
    /// Text in a built-in 5×7 pixel font (digits, letters, . - + : ( ) / = and space), scaled.
    void text(int x, int y, const std::string& s, std::uint32_t rgb, int scale = 1);
    static int textWidth(const std::string& s, int scale = 1) { return static_cast<int>(s.size()) * 6 * scale; }
    /// Writes the image as PNG; false if the file cannot be written.
    bool writePng(const std::filesystem::path& file) const;

private:
    int m_width, m_height;
    std::vector<std::uint8_t> m_rgb;
};

} // namespace dexplan::cli
