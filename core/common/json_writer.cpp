#include "core/common/json_writer.h"

#include "core/common/utf8.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>

namespace dexplan {

JsonWriter::JsonWriter(std::string& out, int indent, int baseDepth)
    : m_out(out)
    , m_indent(indent)
    , m_baseDepth(static_cast<std::size_t>(std::max(0, baseDepth)))
{
}

void JsonWriter::newline(std::size_t depth)
{
    m_out += '\n';
    m_out.append((m_baseDepth + depth) * static_cast<std::size_t>(m_indent), ' ');
}

void JsonWriter::beforeValue()
{
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_levels.empty())
        return;
    Level& l = m_levels.back();
    if (l.count++ > 0)
        m_out += l.layout == Layout::Inline ? ", " : ",";
    if (l.layout == Layout::Lines)
        newline(m_levels.size());
}

JsonWriter& JsonWriter::key(std::string_view k)
{
    beforeValue();
    appendString(m_out, k);
    m_out += ": ";
    m_afterKey = true;
    return *this;
}

void JsonWriter::beginObject(Layout layout)
{
    beforeValue();
    // Inside an inline container everything stays on the line.
    if (!m_levels.empty() && m_levels.back().layout == Layout::Inline)
        layout = Layout::Inline;
    m_out += '{';
    m_levels.push_back({false, layout, 0});
}

void JsonWriter::beginArray(Layout layout)
{
    beforeValue();
    if (!m_levels.empty() && m_levels.back().layout == Layout::Inline)
        layout = Layout::Inline;
    m_out += '[';
    m_levels.push_back({true, layout, 0});
}

void JsonWriter::close(char bracket)
{
    const Level l = m_levels.back();
    m_levels.pop_back();
    if (l.layout == Layout::Lines && l.count > 0)
        newline(m_levels.size());
    m_out += bracket;
}

void JsonWriter::endObject()
{
    close('}');
}

void JsonWriter::endArray()
{
    close(']');
}

void JsonWriter::value(double v)
{
    beforeValue();
    appendNumber(m_out, v);
}

void JsonWriter::value(long long v)
{
    beforeValue();
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    m_out.append(buf, r.ptr);
}

void JsonWriter::value(bool v)
{
    beforeValue();
    m_out += v ? "true" : "false";
}

void JsonWriter::value(std::string_view v)
{
    beforeValue();
    appendString(m_out, v);
}

void JsonWriter::rawValue(std::string_view json)
{
    beforeValue();
    m_out += json;
}

void JsonWriter::null()
{
    beforeValue();
    m_out += "null";
}

void JsonWriter::appendNumber(std::string& out, double d)
{
    if (!std::isfinite(d)) {
        out += "null";
        return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d); // shortest form that reads back as d
    const std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
    out += text;
    // Keep it a floating-point number for readers that distinguish (1.0, not 1).
    if (text.find_first_of(".eE") == std::string_view::npos)
        out += ".0";
}

void JsonWriter::appendString(std::string& out, std::string_view s)
{
    out += '"';
    // The plain prefix (printable ASCII without quote or backslash: all keys) goes in one piece.
    std::size_t plain = 0;
    while (plain < s.size()) {
        const auto c = static_cast<unsigned char>(s[plain]);
        if (c < 0x20 || c >= 0x80 || c == '"' || c == '\\')
            break;
        ++plain;
    }
    out.append(s.substr(0, plain));
    for (std::size_t i = plain; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c >= 0x80) {
            if (const std::size_t n = utf8SequenceLength(s, i)) {
                out.append(s.substr(i, n));
                i += n;
            } else {
                out += "\xEF\xBF\xBD"; // U+FFFD REPLACEMENT CHARACTER
                ++i;
            }
            continue;
        }
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (c < 0x20)
                fmt::format_to(std::back_inserter(out), "\\u{:04x}", c);
            else
                out += static_cast<char>(c);
        }
        ++i;
    }
    out += '"';
}

} // namespace dexplan
