#include "core/common/json_document.h"

#include "core/common/utf8.h"

#include <optional>
#include <regex>
#include <vector>

namespace dexplan::detail {

namespace {

using Json = nlohmann::ordered_json;

std::string join(const std::string& path, std::string_view key)
{
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string index(const std::string& path, std::size_t i)
{
    return path + "[" + std::to_string(i) + "]";
}

/// A SAX handler that builds the document, knows the field path of every value, refuses
/// duplicate keys and numbers out of range, and keeps nlohmann's position of a syntax error.
class Builder final : public nlohmann::json_sax<Json> {
public:
    Builder(const std::string& text, const JsonFileKind& kind)
        : m_text(text)
        , m_kind(kind)
    {
    }

    Json root;
    std::optional<Error> error; // place and message; the file is added by the caller

    bool null() override { return add(Json(nullptr)); }
    bool boolean(bool v) override { return add(Json(v)); }
    bool number_integer(number_integer_t v) override { return add(Json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return add(Json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return add(Json(v)); }
    bool string(string_t& v) override { return add(Json(std::move(v))); }
    bool binary(binary_t&) override { return add(Json(nullptr)); }

    bool start_object(std::size_t) override
    {
        if (tooDeep())
            return false;
        const std::string path = nextPath();
        Json* j = add(Json::object()) ? m_last : nullptr;
        m_stack.push_back({j, false, path, {}});
        return j != nullptr;
    }
    bool key(string_t& k) override
    {
        Frame& f = m_stack.back();
        if (f.value->contains(k)) {
            error = Error{"", join(f.path, k), "duplicate field (a field may appear once in an object)"};
            return false;
        }
        f.key = k;
        return true;
    }
    bool end_object() override
    {
        m_stack.pop_back();
        return true;
    }
    bool start_array(std::size_t) override
    {
        if (tooDeep())
            return false;
        const std::string path = nextPath();
        Json* j = add(Json::array()) ? m_last : nullptr;
        m_stack.push_back({j, true, path, {}});
        return j != nullptr;
    }
    bool end_array() override
    {
        m_stack.pop_back();
        return true;
    }

    bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& ex) override
    {
        if (error)
            return false;
        if (ex.id == 406) {
            // nlohmann reports a number that does not fit a double (1e999) as "number overflow".
            error = Error{"", nextPath(),
                          "expected a finite number, found " + lastToken + " (out of range, at "
                              + textPosition(m_text, position > 0 ? position - 1 : 0) + ")"};
            return false;
        }
        std::string what = ex.what();
        std::string place = textPosition(m_text, position > 0 ? position - 1 : 0);
        static const std::regex at(R"(at line ([0-9]+), column ([0-9]+): )");
        std::smatch m;
        if (std::regex_search(what, m, at)) {
            place = "line " + m[1].str() + ", column " + m[2].str();
            what = m.suffix().str();
        }
        static const std::regex parsing(R"(^syntax error while parsing ([a-z ]+) - )");
        if (std::regex_search(what, m, parsing))
            what = "JSON syntax error in " + m[1].str() + ": " + m.suffix().str();
        else
            what = "JSON syntax error: " + what;
        // Hints for the two mistakes people make most in hand-written JSON.
        if (what.find("unexpected string literal") != std::string::npos)
            what += " (is a comma missing before it?)";
        if (what.find("invalid literal") != std::string::npos && !lastToken.empty()
            && (lastToken.back() == 'N' || lastToken.back() == 'I'))
            what += " (JSON has no NaN or Infinity: numbers must be finite)";
        // nlohmann quotes what it last read as it was: a byte that is no UTF-8 is shown as <0xNN>.
        error = Error{"", place, showInvalidUtf8(what)};
        return false;
    }

private:
    struct Frame {
        Json* value;
        bool array;
        std::string path;
        std::string key;
    };

    // Every open value keeps its field path, which grows with the depth: without a limit, a file
    // of 100,000 brackets (200 KB) would need gigabytes.
    static constexpr std::size_t kMaxDepth = 64;

    bool tooDeep()
    {
        if (m_stack.size() < kMaxDepth)
            return false;
        error = Error{"", m_stack.size() > 1 ? m_stack[1].path : std::string(),
                      "values nested more than " + std::to_string(kMaxDepth) + " levels deep; " + m_kind.name
                          + " needs " + std::to_string(m_kind.neededDepth) + " at most"};
        return true;
    }

    std::string nextPath() const
    {
        if (m_stack.empty())
            return "";
        const Frame& f = m_stack.back();
        return f.array ? index(f.path, f.value->size()) : join(f.path, f.key);
    }

    bool add(Json v)
    {
        if (m_stack.empty()) {
            root = std::move(v);
            m_last = &root;
            return true;
        }
        Frame& f = m_stack.back();
        if (f.array) {
            f.value->push_back(std::move(v));
            m_last = &f.value->back();
        } else {
            (*f.value)[f.key] = std::move(v);
            m_last = &(*f.value)[f.key];
        }
        return true;
    }

    const std::string& m_text;
    const JsonFileKind& m_kind;
    std::vector<Frame> m_stack;
    Json* m_last = nullptr;
};

} // namespace

Expected<nlohmann::ordered_json> parseJsonDocument(const std::string& text, const JsonFileKind& kind)
{
    Builder builder(text, kind);
    const bool parsed = Json::sax_parse(text, &builder, nlohmann::detail::input_format_t::json, true, false);
    if (!parsed || builder.error)
        return std::unexpected(builder.error.value_or(Error{"", "", "JSON syntax error"}));
    return std::move(builder.root);
}

} // namespace dexplan::detail
