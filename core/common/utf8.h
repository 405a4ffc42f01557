#pragma once

// UTF-8 checks for text quoted from files into messages and JSON strings.

#include <cstddef>
#include <string>
#include <string_view>

namespace dexplan {

/// Length of the valid UTF-8 sequence that starts at s[i]: 1 for ASCII, 2 to 4, or 0 where none
/// does (a stray continuation byte, an overlong form, a surrogate, beyond U+10FFFF, cut short).
std::size_t utf8SequenceLength(std::string_view s, std::size_t i);

/// s with every byte that is not part of a valid UTF-8 sequence written as <0xNN>, so that text
/// quoted from a file (a Latin-1 name, a binary file) keeps a message valid UTF-8 and says which
/// byte it was. (JSON string literals replace such bytes with U+FFFD instead: JsonWriter.)
std::string showInvalidUtf8(std::string_view s);

/// The length of the longest prefix of s of at most n bytes that does not cut a UTF-8 sequence.
std::size_t utf8Prefix(std::string_view s, std::size_t n);

} // namespace dexplan
