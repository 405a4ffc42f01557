#pragma once

#include <expected>
#include <string>
#include <string_view>

namespace dexplan {

/// An expected failure (bad input, missing file): where it happened and what was expected.
struct Error {
    std::string file;    ///< the file concerned, empty if none
    std::string place;   ///< line, field path, link or joint name; empty if the whole file
    std::string message; ///< what was expected and what was found

    /// "file: place: message", omitting empty parts; bytes that are not valid UTF-8 are shown
    /// as <0xNN>.
    std::string toString() const;

    /// The same error with a place prefixed, e.g. a field path one level up.
    Error within(const std::string& outerPlace) const;
};

template <class T>
using Expected = std::expected<T, Error>;

/// "line L, column C" (both from 1, the column in bytes) of the byte at offset in text, for places.
std::string textPosition(std::string_view text, std::size_t offset);

/// Shorthand for returning a failure from a function that returns Expected<T>.
inline std::unexpected<Error> fail(std::string file, std::string place, std::string message)
{
    return std::unexpected(Error{std::move(file), std::move(place), std::move(message)});
}

} // namespace dexplan
