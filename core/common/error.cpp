#include "core/common/error.h"

#include "core/common/utf8.h"

#include <algorithm>

namespace dexplan {

std::string Error::toString() const
{
    std::string s;
    for (const std::string* part : {&file, &place}) {
        if (!part->empty()) {
            s += *part;
            s += ": ";
        }
    }
    // Names and texts quoted from files may hold any bytes: the message stays valid UTF-8.
    return showInvalidUtf8(s + message);
}

Error Error::within(const std::string& outerPlace) const
{
    Error e = *this;
    if (outerPlace.empty())
        return e;
    if (e.place.empty())
        e.place = outerPlace;
    else if (e.place.front() == '[')
        e.place = outerPlace + e.place;
    else
        e.place = outerPlace + "." + e.place;
    return e;
}

std::string textPosition(std::string_view text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    std::size_t line = 1, lineStart = 0;
    for (std::size_t i = 0; i < offset; ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart + 1);
}

} // namespace dexplan
