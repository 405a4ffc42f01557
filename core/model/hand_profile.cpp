#include "core/model/hand_profile.h"

#include "core/common/utf8.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace dexplan {

namespace {

using Json = nlohmann::json;

std::string inQuotes(const std::string& s)
{
    return "'" + s + "'";
}

/// Line and column (1-based) of a byte offset in text.
std::string num(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string lineOf(std::string_view text, std::string_view needle)
{
    const std::size_t at = text.find(needle);
    if (needle.empty() || at == std::string_view::npos)
        return "";
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    return "line " + std::to_string(line);
}

/// What a JSON value is, for "expected X, found Y" messages.
std::string kindOf(const Json& v)
{
    if (v.is_number())
        return "a number";
    if (v.is_string())
        return "a string (" + inQuotes(v.get<std::string>()) + ")";
    if (v.is_boolean())
        return "a boolean";
    if (v.is_array())
        return "an array";
    if (v.is_object())
        return "an object";
    return "null";
}

/// Reads the fields of one JSON object, remembering which were used so that the rest can be
/// reported as unknown.
class ObjectReader {
public:
    ObjectReader(const Json& object, std::string path, const std::string& file)
        : m_object(object), m_path(std::move(path)), m_file(file)
    {
    }

    std::string fieldPath(const std::string& key) const { return m_path.empty() ? key : m_path + "." + key; }

    /// The field, or nullptr if absent (then an error is set unless optional).
    const Json* field(const std::string& key, bool optional = false)
    {
        m_known.insert(key);
        const auto it = m_object.find(key);
        if (it == m_object.end()) {
            if (!optional)
                setError(fieldPath(key), "missing field (required)");
            return nullptr;
        }
        return &*it;
    }

    std::string string(const std::string& key, bool optional = false)
    {
        const Json* v = field(key, optional);
        if (!v)
            return {};
        if (!v->is_string()) {
            setError(fieldPath(key), "expected a string, found " + kindOf(*v));
            return {};
        }
        return v->get<std::string>();
    }

    bool boolean(const std::string& key)
    {
        const Json* v = field(key);
        if (!v)
            return false;
        if (!v->is_boolean()) {
            setError(fieldPath(key), "expected true or false, found " + kindOf(*v));
            return false;
        }
        return v->get<bool>();
    }

    double number(const std::string& key)
    {
        const Json* v = field(key);
        return v ? numberValue(*v, fieldPath(key)) : 0.0;
    }

    double numberValue(const Json& v, const std::string& path)
    {
        if (!v.is_number()) {
            setError(path, "expected a number, found " + kindOf(v));
            return 0.0;
        }
        const double d = v.get<double>();
        if (!std::isfinite(d)) {
            setError(path, "expected a finite number");
            return 0.0;
        }
        return d;
    }

    Vec3 vector3(const std::string& key)
    {
        const Json* v = field(key);
        if (!v)
            return Vec3::Zero();
        const std::string path = fieldPath(key);
        if (!v->is_array() || v->size() != 3) {
            setError(path, "expected an array of 3 numbers [x, y, z], found "
                               + (v->is_array() ? "an array of " + std::to_string(v->size()) : kindOf(*v)));
            return Vec3::Zero();
        }
        Vec3 out;
        for (int i = 0; i < 3; ++i)
            out[i] = numberValue((*v)[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]");
        return out;
    }

    /// Reports the first field that was never asked for.
    void checkUnknown()
    {
        for (auto it = m_object.begin(); it != m_object.end(); ++it) {
            if (!m_known.contains(it.key())) {
                std::string known;
                for (const std::string& k : m_known)
                    known += (known.empty() ? "" : ", ") + k;
                setError(fieldPath(it.key()), "unknown field (known fields: " + known + ")");
                return;
            }
        }
    }

    void setError(const std::string& place, const std::string& message)
    {
        if (!m_error)
            m_error = Error{m_file, place, message};
    }

    const std::optional<Error>& error() const { return m_error; }
    void adoptError(const std::optional<Error>& e)
    {
        if (e && !m_error)
            m_error = e;
    }

private:
    const Json& m_object;
    std::string m_path;
    const std::string& m_file;
    std::set<std::string> m_known;
    std::optional<Error> m_error;
};

std::vector<std::string> readStringArray(ObjectReader& r, const Json* v, const std::string& path, bool nonEmpty)
{
    std::vector<std::string> out;
    if (!v)
        return out;
    if (!v->is_array()) {
        r.setError(path, "expected an array of strings, found " + kindOf(*v));
        return out;
    }
    if (nonEmpty && v->empty())
        r.setError(path, "expected at least one entry, found an empty array");
    for (std::size_t i = 0; i < v->size(); ++i) {
        const Json& e = (*v)[i];
        const std::string p = path + "[" + std::to_string(i) + "]";
        if (!e.is_string() || e.get<std::string>().empty()) {
            r.setError(p, "expected a non-empty string, found " + kindOf(e));
            continue;
        }
        out.push_back(e.get<std::string>());
    }
    return out;
}

FingerProfile readFinger(const Json& v, const std::string& path, const std::string& file, std::optional<Error>& error)
{
    FingerProfile f;
    if (!v.is_object()) {
        error = Error{file, path, "expected an object describing a finger, found " + kindOf(v)};
        return f;
    }
    ObjectReader r(v, path, file);
    f.name = r.string("name");
    if (!r.error() && f.name.empty())
        r.setError(r.fieldPath("name"), "expected a non-empty name");
    f.tipLink = r.string("tip_link");
    if (!r.error() && f.tipLink.empty())
        r.setError(r.fieldPath("tip_link"), "expected a link name, found an empty string");
    f.tipCenter_L = r.vector3("tip_center");
    f.tipRadius = r.number("tip_radius");
    if (!r.error() && !(f.tipRadius > 0.0))
        r.setError(r.fieldPath("tip_radius"), "expected a radius > 0 in m, found " + num(f.tipRadius));
    const Vec3 n = r.vector3("pad_normal");
    if (!r.error()) {
        if (n.norm() < 1e-9)
            r.setError(r.fieldPath("pad_normal"), "expected a non-zero direction, found [0, 0, 0]");
        else
            f.padNormal_L = n.normalized();
    }
    const double gammaDeg = r.number("contact_angle_deg");
    if (!r.error() && (gammaDeg < 0.0 || gammaDeg > 180.0))
        r.setError(r.fieldPath("contact_angle_deg"),
                   "expected an angle in [0, 180] degrees, found " + num(gammaDeg));
    f.contactAngle = gammaDeg * std::numbers::pi / 180.0;
    r.checkUnknown();
    error = r.error();
    return f;
}

/// Parses JSON, refusing duplicate keys (the JSON library would silently keep the last).
Expected<Json> parseJson(std::string_view text, const std::string& file)
{
    std::vector<std::set<std::string>> keys;
    std::string duplicate;
    const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
        switch (event) {
        case Json::parse_event_t::object_start:
            keys.emplace_back();
            break;
        case Json::parse_event_t::object_end:
            if (!keys.empty())
                keys.pop_back();
            break;
        case Json::parse_event_t::key:
            if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty())
                duplicate = parsed.get<std::string>();
            break;
        default:
            break;
        }
        return true;
    };
    Json json;
    try {
        json = Json::parse(text.begin(), text.end(), callback);
    } catch (const Json::parse_error& e) {
        std::string what = e.what();
        // The library's message repeats the position; keep only what it says went wrong.
        const std::size_t column = what.find("column ");
        const std::size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
        if (colon != std::string::npos)
            what = what.substr(colon + 2);
        const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
        return fail(file, textPosition(text, byte), "not valid JSON: " + showInvalidUtf8(what));
    } catch (const Json::exception& e) {
        // Number overflow and the like: find the offending literal for the line.
        std::string what = e.what();
        const std::size_t close = what.find("] ");
        if (close != std::string::npos)
            what = what.substr(close + 2);
        std::string place;
        const std::size_t q1 = what.find('\''), q2 = what.rfind('\'');
        if (q1 != std::string::npos && q2 > q1)
            place = lineOf(text, std::string_view(what).substr(q1 + 1, q2 - q1 - 1));
        return fail(file, place, "not a usable JSON value: " + what + " (expected a finite number)");
    }
    if (!duplicate.empty())
        return fail(file, lineOf(text, "\"" + duplicate + "\""),
                    "duplicate field " + inQuotes(duplicate) + " (each field may appear once)");
    return json;
}

} // namespace

Expected<HandProfile> parseHandProfile(std::string_view text, const std::filesystem::path& baseDir,
                                       const std::string& file)
{
    auto parsed = parseJson(text, file);
    if (!parsed)
        return std::unexpected(parsed.error());
    const Json& root = *parsed;
    if (!root.is_object())
        return fail(file, "", "expected a JSON object with the hand profile fields, found " + kindOf(root));

    HandProfile p;
    p.text = std::string(text);
    ObjectReader r(root, "", file);

    const std::string format = r.string("format");
    if (!r.error() && format != HandProfile::kFormat)
        r.setError("format", "expected " + inQuotes(std::string(HandProfile::kFormat)) + ", found " + inQuotes(format));
    if (const Json* v = r.field("version"); v && !r.error()) {
        if (!v->is_number_integer())
            r.setError("version", "expected an integer, found " + kindOf(*v));
        else if (v->get<long long>() != HandProfile::kVersion)
            r.setError("version", "expected version " + std::to_string(HandProfile::kVersion) + ", found "
                                      + std::to_string(v->get<long long>())
                                      + (v->get<long long>() > HandProfile::kVersion ? " (a newer format)" : ""));
    }
    if (const std::optional<Error>& e = r.error())
        return std::unexpected(*e); // the rest means nothing in an unknown format

    p.name = r.string("name");
    if (!r.error() && p.name.empty())
        r.setError("name", "expected a non-empty name");
    p.description = r.string("description", true);
    const std::string urdf = r.string("urdf");
    if (!r.error() && urdf.empty())
        r.setError("urdf", "expected the path of the URDF file, found an empty string");
    p.urdf = (baseDir / std::filesystem::path(urdf)).lexically_normal();
    p.planar = r.boolean("planar");

    p.palmLinks = readStringArray(r, r.field("palm_links"), "palm_links", true);
    {
        std::set<std::string> seen;
        for (std::size_t i = 0; i < p.palmLinks.size(); ++i)
            if (!seen.insert(p.palmLinks[i]).second)
                r.setError("palm_links[" + std::to_string(i) + "]", "link " + inQuotes(p.palmLinks[i]) + " is listed twice");
    }

    if (const Json* v = r.field("fingers"); v) {
        if (!v->is_array() || v->empty()) {
            r.setError("fingers", "expected a non-empty array of finger objects, found "
                                      + (v->is_array() ? std::string("an empty array") : kindOf(*v)));
        } else {
            std::set<std::string> names;
            for (std::size_t i = 0; i < v->size(); ++i) {
                const std::string path = "fingers[" + std::to_string(i) + "]";
                std::optional<Error> e;
                FingerProfile f = readFinger((*v)[i], path, file, e);
                r.adoptError(e);
                if (!e && !names.insert(f.name).second)
                    r.setError(path + ".name", "finger name " + inQuotes(f.name) + " is used twice");
                p.fingers.push_back(std::move(f));
            }
        }
    }

    for (const std::string& s : readStringArray(r, r.field("package_paths", true), "package_paths", false))
        p.packagePaths.push_back((baseDir / std::filesystem::path(s)).lexically_normal());

    if (const Json* v = r.field("base_joint_values", true); v) {
        if (!v->is_object()) {
            r.setError("base_joint_values", "expected an object {\"joint\": value in rad or m}, found " + kindOf(*v));
        } else {
            for (auto it = v->begin(); it != v->end(); ++it)
                p.baseJointValues[it.key()] = r.numberValue(it.value(), "base_joint_values." + it.key());
        }
    }

    r.checkUnknown();
    if (const std::optional<Error>& e = r.error())
        return std::unexpected(*e);
    return p;
}

Expected<HandProfile> readHandProfile(const std::filesystem::path& file)
{
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        return fail(name, "", "hand profile not found");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return fail(name, "", "cannot open the hand profile for reading");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::filesystem::path absolute = std::filesystem::absolute(file, ec);
    auto p = parseHandProfile(buffer.str(), (ec ? file : absolute).parent_path(), name);
    if (p)
        p->file = ec ? file : absolute.lexically_normal();
    return p;
}

} // namespace dexplan
