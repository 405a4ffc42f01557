#pragma once
// A streaming JSON writer for large outputs (result files with 10⁵ start poses), where building a
// document tree first costs more than the planning. Objects and arrays are written either one
// member per line, indented, or inline on one line; the output is always valid JSON.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace dexplan {

class JsonWriter {
public:
    enum class Layout { Lines, Inline };

    /// baseDepth: the nesting of what is written inside a document another writer makes (its
    /// line breaks are indented as deep), 0 for a document of its own.
    explicit JsonWriter(std::string& out, int indent = 1, int baseDepth = 0);

    void beginObject(Layout layout = Layout::Lines);
    void endObject();
    void beginArray(Layout layout = Layout::Lines);
    void endArray();
    /// The next member's key (inside an object).
    JsonWriter& key(std::string_view k);

    void value(double v);            ///< shortest round-trip form, always with a '.' or exponent; null if not finite
    void value(long long v);
    void value(int v) { value(static_cast<long long>(v)); }
    void value(bool v);
    void value(std::string_view v);  ///< escaped; invalid UTF-8 bytes become U+FFFD
    void value(const char* v) { value(std::string_view(v)); }
    void value(const std::string& v) { value(std::string_view(v)); }
    void null();
    /// A value rendered elsewhere (one complete JSON value, e.g. by another JsonWriter on its own
    /// string), placed like any other value.
    void rawValue(std::string_view json);

    /// Writes s as a JSON string literal to out (quotes included).
    static void appendString(std::string& out, std::string_view s);
    /// Writes d as a JSON number (null if not finite).
    static void appendNumber(std::string& out, double d);

private:
    struct Level {
        bool array;
        Layout layout;
        int count;
    };
    void beforeValue();
    void close(char bracket);
    void newline(std::size_t depth);

    std::string& m_out;
    int m_indent;
    std::size_t m_baseDepth;
    std::vector<Level> m_levels;
    bool m_afterKey = false;
};

} // namespace dexplan
