#include "core/model/task_io.h"

#include "core/common/json_document.h"
#include "core/common/json_writer.h"
#include "core/common/utf8.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <system_error>

namespace dexplan {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::string_view kFormat = "dexplan-task";
constexpr int kVersion = 1;
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;
constexpr long long kMaxViaPoints = 100'000;
constexpr long long kMaxShellPoints = 10'000'000;

std::string join(const std::string& path, std::string_view key)
{
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string index(const std::string& path, std::size_t i)
{
    return path + "[" + std::to_string(i) + "]";
}

/// s as a JSON string literal, for messages: escaped, invalid UTF-8 replaced.
std::string jsonString(std::string_view s)
{
    std::string out;
    JsonWriter::appendString(out, s);
    return out;
}

std::string withPrecision(double v, int precision)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
    return std::string(buf, r.ptr);
}

double parseDouble(const std::string& s)
{
    double v = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

// ---------------------------------------------------------------------------------------------
// Reading the document: the first error wins; readers return a default after an error.

struct Ctx {
    std::string file;
    fs::path folder;
    std::optional<Error> error;
    bool planar = false;

    bool ok() const { return !error; }
    void fail(const std::string& place, std::string message)
    {
        if (!error)
            error = Error{file, place, std::move(message)};
    }
};

std::string describe(const Json& j)
{
    switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::number_integer: return std::to_string(j.get<long long>());
    case Json::value_t::number_unsigned: return std::to_string(j.get<unsigned long long>());
    case Json::value_t::number_float: return formatNumber(j.get<double>());
    case Json::value_t::string: {
        std::string s = j.get<std::string>();
        if (s.size() > 40)
            s = s.substr(0, utf8Prefix(s, 37)) + "...";
        return "the string " + jsonString(s);
    }
    case Json::value_t::object: return "an object";
    case Json::value_t::array:
        return j.empty() ? "an empty array" : "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " value" : " values");
    default: return "an unsupported value";
    }
}

std::string listOf(std::initializer_list<std::string_view> keys)
{
    std::string s;
    for (std::string_view k : keys) {
        if (!s.empty())
            s += ", ";
        s += k;
    }
    return s;
}

// Refuses fields that are not in `allowed`; `unused` explains fields known elsewhere.
void checkKeys(Ctx& c, const Json& obj, const std::string& path, std::initializer_list<std::string_view> allowed,
               const std::map<std::string, std::string>& unused = {})
{
    for (const auto& [k, v] : obj.items()) {
        if (std::find(allowed.begin(), allowed.end(), k) != allowed.end())
            continue;
        if (const auto it = unused.find(k); it != unused.end())
            c.fail(join(path, k), it->second);
        else
            c.fail(join(path, k), "unknown field; expected one of: " + listOf(allowed));
        return;
    }
}

const Json* member(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool required)
{
    const auto it = obj.find(std::string(key));
    if (it == obj.end()) {
        if (required)
            c.fail(join(path, key), "required field is missing");
        return nullptr;
    }
    return &*it;
}

// An object member that must itself be an object (or absent when optional).
const Json* section(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool required)
{
    const Json* j = member(c, obj, path, key, required);
    if (j && !j->is_object()) {
        c.fail(join(path, key), "expected an object, found " + describe(*j));
        return nullptr;
    }
    return j;
}

enum class Range { Any, Positive, NonNegative };

std::optional<double> asNumber(Ctx& c, const Json& j, const std::string& path)
{
    if (!j.is_number()) {
        c.fail(path, "expected a number, found " + describe(j));
        return std::nullopt;
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
        c.fail(path, "expected a finite number, found " + describe(j));
        return std::nullopt;
    }
    return v;
}

bool inRange(Ctx& c, double v, const std::string& path, Range range, std::string_view unit)
{
    const std::string u = unit.empty() ? "" : " " + std::string(unit);
    if (range == Range::Positive && !(v > 0.0)) {
        c.fail(path, "expected a number > 0" + u + ", found " + formatNumber(v));
        return false;
    }
    if (range == Range::NonNegative && !(v >= 0.0)) {
        c.fail(path, "expected a number >= 0" + u + ", found " + formatNumber(v));
        return false;
    }
    return true;
}

double number(Ctx& c, const Json& obj, const std::string& path, std::string_view key, double fallback, Range range,
              std::string_view unit, bool required = false)
{
    const Json* j = member(c, obj, path, key, required);
    if (!j)
        return fallback;
    const std::optional<double> v = asNumber(c, *j, join(path, key));
    if (!v || !inRange(c, *v, join(path, key), range, unit))
        return fallback;
    return *v;
}

long long integer(Ctx& c, const Json& obj, const std::string& path, std::string_view key, long long fallback,
                  long long lo, long long hi, bool required = false)
{
    const Json* j = member(c, obj, path, key, required);
    if (!j)
        return fallback;
    const std::string p = join(path, key);
    if (!j->is_number_integer()) {
        c.fail(p, "expected an integer, found " + describe(*j));
        return fallback;
    }
    const bool big = j->is_number_unsigned() && j->get<unsigned long long>() > static_cast<unsigned long long>(hi);
    const long long v = big ? hi + 1 : j->get<long long>();
    if (v < lo || v > hi) {
        c.fail(p, "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found "
                      + describe(*j));
        return fallback;
    }
    return v;
}

bool boolean(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool fallback)
{
    const Json* j = member(c, obj, path, key, false);
    if (!j)
        return fallback;
    if (!j->is_boolean()) {
        c.fail(join(path, key), "expected true or false, found " + describe(*j));
        return fallback;
    }
    return j->get<bool>();
}

std::string text(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool required,
                 bool nonEmpty = false)
{
    const Json* j = member(c, obj, path, key, required);
    if (!j)
        return {};
    if (!j->is_string()) {
        c.fail(join(path, key), "expected a string, found " + describe(*j));
        return {};
    }
    std::string s = j->get<std::string>();
    if (nonEmpty && s.empty())
        c.fail(join(path, key), "expected a non-empty string, found \"\"");
    return s;
}

std::optional<Vec3> asVec3(Ctx& c, const Json& j, const std::string& path, Range range = Range::Any,
                           std::string_view unit = {})
{
    if (!j.is_array() || j.size() != 3) {
        c.fail(path, "expected an array of 3 numbers, found " + describe(j));
        return std::nullopt;
    }
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) {
        const std::optional<double> x = asNumber(c, j[i], index(path, i));
        if (!x || !inRange(c, *x, index(path, i), range, unit))
            return std::nullopt;
        v[static_cast<Eigen::Index>(i)] = *x;
    }
    return v;
}

std::optional<Vec3> vec3(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool required,
                         Range range = Range::Any, std::string_view unit = {})
{
    const Json* j = member(c, obj, path, key, required);
    if (!j)
        return std::nullopt;
    return asVec3(c, *j, join(path, key), range, unit);
}

// Roll, pitch, yaw in degrees within the ranges that make the rotation's angles unique.
std::optional<Vec3> rpyDegrees(Ctx& c, const Json& obj, const std::string& path, std::string_view key, bool required)
{
    const std::optional<Vec3> deg = vec3(c, obj, path, key, required);
    if (!deg)
        return std::nullopt;
    const std::string p = join(path, key);
    for (int i = 0; i < 3; ++i) {
        const double limit = i == 1 ? 90.0 : 180.0;
        if (std::abs((*deg)[i]) > limit) {
            c.fail(index(p, static_cast<std::size_t>(i)),
                   std::string("expected ") + (i == 0 ? "roll" : i == 1 ? "pitch" : "yaw") + " in [-"
                       + formatNumber(limit) + ", " + formatNumber(limit) + "] degrees, found "
                       + formatNumber((*deg)[i]));
            return std::nullopt;
        }
    }
    return Vec3(degToRad(deg->x()), degToRad(deg->y()), degToRad(deg->z()));
}

// Angles of a range (region): any value in [-180, 180] degrees.
std::optional<Vec3> angleDegrees(Ctx& c, const Json& obj, const std::string& path, std::string_view key,
                                 Range range = Range::Any)
{
    const std::optional<Vec3> deg = vec3(c, obj, path, key, false, range, "degrees");
    if (!deg)
        return std::nullopt;
    for (int i = 0; i < 3; ++i)
        if (std::abs((*deg)[i]) > 180.0) {
            c.fail(index(join(path, key), static_cast<std::size_t>(i)),
                   "expected an angle in [-180, 180] degrees, found " + formatNumber((*deg)[i]));
            return std::nullopt;
        }
    return Vec3(degToRad(deg->x()), degToRad(deg->y()), degToRad(deg->z()));
}

// Components that must be 0 in the plane: `axes` lists them.
void planarZero(Ctx& c, const Vec3& v, const std::string& path, std::initializer_list<int> axes, bool rotation,
                const Vec3* display = nullptr)
{
    if (!c.planar)
        return;
    for (int i : axes)
        if (v[i] != 0.0) {
            const double shown = display ? (*display)[i] : v[i];
            c.fail(index(path, static_cast<std::size_t>(i)),
                   std::string(rotation ? "a planar task (hand.planar) rotates only about z"
                                        : "a planar task (hand.planar) lies in the x-y plane")
                       + ": expected 0, found " + formatNumber(shown));
            return;
        }
}

fs::path resolvePath(Ctx& c, const std::string& s, const std::string& path)
{
    if (s.empty()) {
        c.fail(path, "expected a path, found \"\"");
        return {};
    }
    if (s.find('\\') != std::string::npos) {
        c.fail(path, "expected '/' as the path separator, found '\\' in " + jsonString(s));
        return {};
    }
    const fs::path p(s);
    return (p.is_absolute() ? p : c.folder / p).lexically_normal();
}

// ---- sections

void readHand(Ctx& c, const Json& root, Task& t)
{
    const Json* hand = section(c, root, "", "hand", true);
    if (!hand)
        return;
    const std::string path = "hand";
    checkKeys(c, *hand, path, {"profile", "package_paths", "fingers", "planar"});
    t.handProfile = resolvePath(c, text(c, *hand, path, "profile", true), join(path, "profile"));
    if (const Json* pkg = member(c, *hand, path, "package_paths", false)) {
        if (!pkg->is_array()) {
            c.fail(join(path, "package_paths"), "expected an array of paths, found " + describe(*pkg));
        } else {
            for (std::size_t i = 0; i < pkg->size(); ++i) {
                const std::string p = index(join(path, "package_paths"), i);
                if (!(*pkg)[i].is_string()) {
                    c.fail(p, "expected a path string, found " + describe((*pkg)[i]));
                    break;
                }
                t.packagePaths.push_back(resolvePath(c, (*pkg)[i].get<std::string>(), p));
            }
        }
    }
    t.declaredPlanar = boolean(c, *hand, path, "planar", false);
    c.planar = t.declaredPlanar;
    const Json* fingers = member(c, *hand, path, "fingers", true);
    if (!fingers)
        return;
    const std::string fp = join(path, "fingers");
    if (!fingers->is_array()) {
        c.fail(fp, "expected an array of finger names, found " + describe(*fingers));
        return;
    }
    for (std::size_t i = 0; i < fingers->size(); ++i) {
        const Json& f = (*fingers)[i];
        if (!f.is_string() || f.get<std::string>().empty()) {
            c.fail(index(fp, i), "expected a finger name, found " + describe(f));
            return;
        }
        const std::string name = f.get<std::string>();
        if (std::find(t.fingers.begin(), t.fingers.end(), name) != t.fingers.end()) {
            c.fail(index(fp, i), "finger " + jsonString(name) + " is listed twice");
            return;
        }
        t.fingers.push_back(name);
    }
    const std::size_t needed = t.declaredPlanar ? 2 : 3;
    if (c.ok() && t.fingers.size() < needed)
        c.fail(fp, "expected at least " + std::to_string(needed) + " fingers for force closure "
                       + (t.declaredPlanar ? "in the plane" : "in space") + ", found "
                       + std::to_string(t.fingers.size()));
}

void readObject(Ctx& c, const Json& root, Task& t)
{
    const Json* obj = section(c, root, "", "object", true);
    if (!obj)
        return;
    const std::string path = "object";
    ObjectSpec& o = t.object;
    const std::string shape = text(c, *obj, path, "shape", true);
    if (!c.ok())
        return;
    const std::optional<ObjectKind> kind = objectKindFromName(shape);
    if (!kind) {
        c.fail(join(path, "shape"),
               "expected \"mesh\", \"box\", \"rectangle\", \"sphere\" or \"cylinder\", found " + jsonString(shape));
        return;
    }
    o.kind = *kind;
    const std::string unused = "not used by a " + shape + " object";
    const std::map<std::string, std::string> others{
        {"file", unused}, {"scale", unused}, {"size", unused}, {"radius", unused}, {"length", unused}};
    switch (o.kind) {
    case ObjectKind::Mesh:
        checkKeys(c, *obj, path, {"shape", "file", "scale", "mass", "density", "center_of_mass", "spacing", "max_points"}, others);
        break;
    case ObjectKind::Box:
    case ObjectKind::Rectangle:
        checkKeys(c, *obj, path, {"shape", "size", "mass", "density", "center_of_mass", "spacing", "max_points"}, others);
        break;
    case ObjectKind::Sphere:
        checkKeys(c, *obj, path, {"shape", "radius", "mass", "density", "center_of_mass", "spacing", "max_points"}, others);
        break;
    case ObjectKind::Cylinder:
        checkKeys(c, *obj, path,
                  {"shape", "radius", "length", "mass", "density", "center_of_mass", "spacing", "max_points"}, others);
        break;
    }
    if (c.planar && o.kind != ObjectKind::Rectangle) {
        c.fail(join(path, "shape"), "a planar task (hand.planar) needs a \"rectangle\" object, found " + jsonString(shape));
        return;
    }
    if (!c.planar && o.kind == ObjectKind::Rectangle) {
        c.fail(join(path, "shape"), "a \"rectangle\" is the object of planar tasks (hand.planar); use a \"box\"");
        return;
    }

    switch (o.kind) {
    case ObjectKind::Mesh: {
        o.mesh = resolvePath(c, text(c, *obj, path, "file", true), join(path, "file"));
        if (const Json* s = member(c, *obj, path, "scale", false)) {
            const std::string sp = join(path, "scale");
            if (s->is_number()) {
                if (const auto v = asNumber(c, *s, sp))
                    o.scale = Vec3::Constant(*v);
            } else if (s->is_array()) {
                if (const auto v = asVec3(c, *s, sp))
                    o.scale = *v;
            } else {
                c.fail(sp, "expected a number or an array of 3 numbers, found " + describe(*s));
            }
            if (c.ok() && (o.scale.array() == 0.0).any())
                c.fail(sp, "expected non-zero scale factors, found 0");
        }
        break;
    }
    case ObjectKind::Box:
    case ObjectKind::Rectangle:
        if (const auto v = vec3(c, *obj, path, "size", true, Range::Positive, "m"))
            o.size = *v;
        break;
    case ObjectKind::Sphere:
        o.radius = number(c, *obj, path, "radius", 0.0, Range::Positive, "m", true);
        break;
    case ObjectKind::Cylinder:
        o.radius = number(c, *obj, path, "radius", 0.0, Range::Positive, "m", true);
        o.length = number(c, *obj, path, "length", 0.0, Range::Positive, "m", true);
        break;
    }
    o.mass = number(c, *obj, path, "mass", 0.0, Range::Positive, "kg");
    o.density = number(c, *obj, path, "density", 1000.0, Range::Positive, "kg/m³");
    o.centerOfMass = vec3(c, *obj, path, "center_of_mass", false);
    if (o.centerOfMass && o.kind == ObjectKind::Rectangle && o.centerOfMass->z() != 0.0)
        c.fail(index(join(path, "center_of_mass"), 2),
               "a rectangle's centre of mass lies on its mid-plane: expected 0, found "
                   + formatNumber(o.centerOfMass->z()));
    o.spacing = number(c, *obj, path, "spacing", 0.01, Range::Positive, "m");
    o.maxPoints = static_cast<std::size_t>(integer(c, *obj, path, "max_points", 20000, 1, kMaxShellPoints));
}

void readMotion(Ctx& c, const Json& root, Task& t)
{
    const Json* motion = section(c, root, "", "motion", true);
    if (!motion)
        return;
    const std::string path = "motion";
    checkKeys(c, *motion, path, {"waypoints", "via_points"});
    const Json* wps = member(c, *motion, path, "waypoints", true);
    if (wps) {
        const std::string wp = join(path, "waypoints");
        if (!wps->is_array() || wps->empty()) {
            c.fail(wp, "expected an array of at least one waypoint, found " + describe(*wps));
        } else {
            for (std::size_t i = 0; i < wps->size() && c.ok(); ++i) {
                const Json& w = (*wps)[i];
                const std::string p = index(wp, i);
                if (!w.is_object()) {
                    c.fail(p, "expected an object with dp and drpy_deg, found " + describe(w));
                    break;
                }
                checkKeys(c, w, p, {"dp", "drpy_deg"});
                Motion m;
                if (const auto dp = vec3(c, w, p, "dp", true, Range::Any, "m")) {
                    m.dp = *dp;
                    planarZero(c, m.dp, join(p, "dp"), {2}, false);
                }
                if (const auto drpy = rpyDegrees(c, w, p, "drpy_deg", false)) {
                    const Vec3 shown = *drpy * (180.0 / kPi);
                    planarZero(c, *drpy, join(p, "drpy_deg"), {0, 1}, true, &shown);
                    m.dR = rotationFromRpy(*drpy);
                }
                t.waypoints.push_back(m);
            }
        }
    }
    t.viaPoints = static_cast<int>(integer(c, *motion, path, "via_points", 10, 2, kMaxViaPoints));
}

void readLoad(Ctx& c, const Json& root, Task& t)
{
    const Json* load = section(c, root, "", "load", false);
    if (!load)
        return;
    const std::string path = "load";
    checkKeys(c, *load, path, {"force", "torque", "weight", "gravity"});
    if (const auto f = vec3(c, *load, path, "force", false)) {
        t.forceExt = *f;
        planarZero(c, t.forceExt, join(path, "force"), {2}, false);
    }
    if (const auto tau = vec3(c, *load, path, "torque", false)) {
        t.torqueExt = *tau;
        if (c.planar)
            for (int i : {0, 1})
                if (t.torqueExt[i] != 0.0) {
                    c.fail(index(join(path, "torque"), static_cast<std::size_t>(i)),
                           "a planar task (hand.planar) has torques only about z: expected 0, found "
                               + formatNumber(t.torqueExt[i]));
                    break;
                }
    }
    t.addWeight = boolean(c, *load, path, "weight", false);
    t.gravity = number(c, *load, path, "gravity", 9.81, Range::Positive, "m/s²");
}

void readContact(Ctx& c, const Json& root, Task& t)
{
    t.coneEdges = c.planar ? 2 : 8;
    const Json* contact = section(c, root, "", "contact", false);
    if (!contact)
        return;
    const std::string path = "contact";
    checkKeys(c, *contact, path, {"mu", "cone_edges", "torque_scale", "force_model"});
    t.mu = number(c, *contact, path, "mu", 0.5, Range::NonNegative, {});
    if (c.planar) {
        t.coneEdges = static_cast<int>(integer(c, *contact, path, "cone_edges", 2, 1, 64));
        if (c.ok() && t.coneEdges != 2)
            c.fail(join(path, "cone_edges"), "a planar task (hand.planar) has 2 friction cone edges, found "
                                                 + std::to_string(t.coneEdges));
    } else {
        t.coneEdges = static_cast<int>(integer(c, *contact, path, "cone_edges", 8, 3, 64));
    }
    if (member(c, *contact, path, "torque_scale", false))
        t.torqueScale = number(c, *contact, path, "torque_scale", 1.0, Range::Positive, "m");
    if (const Json* fm = member(c, *contact, path, "force_model", false)) {
        const std::string p = join(path, "force_model");
        if (!fm->is_string()) {
            c.fail(p, "expected \"min-norm\" or \"friction\", found " + describe(*fm));
        } else if (const auto m = forceModelFromName(fm->get<std::string>())) {
            t.forceModel = *m;
        } else {
            c.fail(p, "expected \"min-norm\" or \"friction\", found " + jsonString(fm->get<std::string>()));
        }
    }
}

void readPenalty(Ctx& c, const Json& root, Task& t)
{
    const Json* penalty = section(c, root, "", "penalty", false);
    if (!penalty)
        return;
    checkKeys(c, *penalty, "penalty", {"lambda_q", "lambda_a"});
    t.lambdaQ = number(c, *penalty, "penalty", "lambda_q", 10.0, Range::Positive, {});
    t.lambdaA = number(c, *penalty, "penalty", "lambda_a", 10.0, Range::Positive, {});
}

void readPlanner(Ctx& c, const Json& root, Task& t)
{
    const Json* planner = section(c, root, "", "planner", false);
    if (!planner)
        return;
    const std::string path = "planner";
    checkKeys(c, *planner, path, {"map_resolution", "top_k", "collision_tolerance"});
    t.mapResolution = number(c, *planner, path, "map_resolution", 0.002, Range::Positive, "m");
    t.topK = static_cast<int>(integer(c, *planner, path, "top_k", 20, 1, 1'000'000));
    t.collisionTolerance = number(c, *planner, path, "collision_tolerance", 1e-4, Range::NonNegative, "m");
}

void readStartPoses(Ctx& c, const Json& problem, const std::string& path, Task& t)
{
    const Json* poses = member(c, problem, path, "start_poses", true);
    if (!poses)
        return;
    const std::string pp = join(path, "start_poses");
    if (!poses->is_array() || poses->empty()) {
        c.fail(pp, "expected an array of at least one start pose, found " + describe(*poses));
        return;
    }
    for (std::size_t i = 0; i < poses->size() && c.ok(); ++i) {
        const Json& j = (*poses)[i];
        const std::string p = index(pp, i);
        if (!j.is_object()) {
            c.fail(p, "expected an object with position and rpy_deg, found " + describe(j));
            return;
        }
        checkKeys(c, j, p, {"position", "rpy_deg"});
        const Vec3 pos = vec3(c, j, p, "position", true, Range::Any, "m").value_or(Vec3::Zero());
        planarZero(c, pos, join(p, "position"), {2}, false);
        const Vec3 rpy = rpyDegrees(c, j, p, "rpy_deg", false).value_or(Vec3::Zero());
        const Vec3 shown = rpy * (180.0 / kPi);
        planarZero(c, rpy, join(p, "rpy_deg"), {0, 1}, true, &shown);
        t.startPoses.push_back(makePose(pos, rpy));
    }
    if (c.ok() && t.startPoses.size() > kMaxStartPoses)
        c.fail(pp, "expected at most " + std::to_string(kMaxStartPoses) + " start poses, found "
                       + std::to_string(t.startPoses.size()));
}

void readRegion(Ctx& c, const Json& problem, const std::string& ppath, Task& t)
{
    const Json* region = section(c, problem, ppath, "region", true);
    if (!region)
        return;
    const std::string path = join(ppath, "region");
    StartRegion& r = t.region;
    r.automatic = boolean(c, *region, path, "automatic", false);
    if (r.automatic) {
        const std::string why = "not used by an automatic region (the box comes from the hand workspace)";
        checkKeys(c, *region, path,
                  {"automatic", "step", "rpy_min_deg", "rpy_max_deg", "rpy_step_deg", "orientation_rpy_deg"},
                  {{"min", why}, {"max", why}});
    } else {
        checkKeys(c, *region, path,
                  {"automatic", "min", "max", "step", "rpy_min_deg", "rpy_max_deg", "rpy_step_deg", "orientation_rpy_deg"});
        r.min = vec3(c, *region, path, "min", true, Range::Any, "m").value_or(Vec3::Zero());
        r.max = vec3(c, *region, path, "max", true, Range::Any, "m").value_or(Vec3::Zero());
        for (int i = 0; i < 3 && c.ok(); ++i)
            if (r.min[i] > r.max[i])
                c.fail(index(join(path, "max"), static_cast<std::size_t>(i)),
                       "expected max >= min (" + formatNumber(r.min[i]) + "), found " + formatNumber(r.max[i]));
        if (c.ok() && c.planar) {
            planarZero(c, r.min, join(path, "min"), {2}, false);
            planarZero(c, r.max, join(path, "max"), {2}, false);
        }
    }
    if (const auto step = vec3(c, *region, path, "step", false, Range::Positive, "m"))
        r.step = *step;
    if (const auto v = angleDegrees(c, *region, path, "rpy_min_deg"))
        r.rpyMin = *v;
    if (const auto v = angleDegrees(c, *region, path, "rpy_max_deg"))
        r.rpyMax = *v;
    if (const auto v = angleDegrees(c, *region, path, "rpy_step_deg", Range::NonNegative))
        r.rpyStep = *v;
    if (const auto v = rpyDegrees(c, *region, path, "orientation_rpy_deg", false))
        r.orientation = *v;
    if (!c.ok())
        return;
    for (int i = 0; i < 3 && c.ok(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        if (r.rpyMin[i] > r.rpyMax[i])
            c.fail(index(join(path, "rpy_max_deg"), k),
                   "expected rpy_max_deg >= rpy_min_deg (" + formatNumber(radToDeg(r.rpyMin[i])) + "), found "
                       + formatNumber(radToDeg(r.rpyMax[i])));
        else if (r.rpyStep[i] == 0.0 && r.rpyMin[i] != r.rpyMax[i])
            c.fail(index(join(path, "rpy_step_deg"), k),
                   "expected a step > 0 for the range " + formatNumber(radToDeg(r.rpyMin[i])) + " to "
                       + formatNumber(radToDeg(r.rpyMax[i])) + " degrees, found 0");
    }
    if (c.ok() && c.planar) {
        const Vec3 lo = r.rpyMin * (180.0 / kPi), hi = r.rpyMax * (180.0 / kPi), o = r.orientation * (180.0 / kPi);
        planarZero(c, r.rpyMin, join(path, "rpy_min_deg"), {0, 1}, true, &lo);
        planarZero(c, r.rpyMax, join(path, "rpy_max_deg"), {0, 1}, true, &hi);
        planarZero(c, r.orientation, join(path, "orientation_rpy_deg"), {0, 1}, true, &o);
    }
    if (!c.ok())
        return;
    // Count in floating point: a careless step must be reported, not overflow.
    double positions = 1.0, orientations = 1.0;
    std::string factors;
    for (int i = 0; i < 3; ++i) {
        const double n = r.automatic ? 1.0
            : (r.max[i] > r.min[i] ? std::floor((r.max[i] - r.min[i]) / r.step[i] + 1e-9) + 1.0 : 1.0);
        positions *= n;
        factors += (i ? " × " : "") + formatNumber(n);
    }
    for (int i = 0; i < 3; ++i)
        orientations *= r.rpyMax[i] > r.rpyMin[i] ? std::floor((r.rpyMax[i] - r.rpyMin[i]) / r.rpyStep[i] + 1e-9) + 1.0 : 1.0;
    if (positions * orientations > static_cast<double>(kMaxStartPoses)) {
        std::ostringstream count;
        count.precision(3);
        count << positions * orientations;
        c.fail(path, "the region has " + count.str() + " start poses (" + factors + " positions × "
                         + formatNumber(orientations) + " orientations), more than the limit of "
                         + std::to_string(kMaxStartPoses) + "; use larger steps or a smaller box");
    }
}

void readGrasps(Ctx& c, const Json& problem, const std::string& ppath, Task& t)
{
    const Json* grasps = member(c, problem, ppath, "grasps", true);
    if (!grasps)
        return;
    const std::string gp = join(ppath, "grasps");
    if (!grasps->is_array() || grasps->empty()) {
        c.fail(gp, "expected an array of at least one grasp, found " + describe(*grasps));
        return;
    }
    for (std::size_t i = 0; i < grasps->size() && c.ok(); ++i) {
        const Json& g = (*grasps)[i];
        const std::string p = index(gp, i);
        if (!g.is_object()) {
            c.fail(p, "expected an object with name and contacts, found " + describe(g));
            return;
        }
        checkKeys(c, g, p, {"name", "contacts"});
        CandidateGrasp grasp;
        grasp.name = text(c, g, p, "name", true, true);
        for (const CandidateGrasp& other : t.grasps)
            if (c.ok() && other.name == grasp.name)
                c.fail(join(p, "name"), "grasp name " + jsonString(grasp.name) + " is used twice");
        const Json* contacts = member(c, g, p, "contacts", true);
        if (!c.ok() || !contacts)
            return;
        const std::string cp = join(p, "contacts");
        if (!contacts->is_array()) {
            c.fail(cp, "expected an array of contacts, found " + describe(*contacts));
            return;
        }
        for (std::size_t k = 0; k < contacts->size() && c.ok(); ++k) {
            const Json& j = (*contacts)[k];
            const std::string kp = index(cp, k);
            if (!j.is_object()) {
                c.fail(kp, "expected an object with finger, point and normal, found " + describe(j));
                return;
            }
            checkKeys(c, j, kp, {"finger", "point", "normal"});
            CandidateContact contact;
            contact.finger = text(c, j, kp, "finger", true, true);
            if (c.ok() && std::find(t.fingers.begin(), t.fingers.end(), contact.finger) == t.fingers.end()) {
                std::string names;
                for (const std::string& f : t.fingers)
                    names += (names.empty() ? "" : ", ") + jsonString(f);
                c.fail(join(kp, "finger"), "expected one of the used fingers (hand.fingers: " + names + "), found "
                                               + jsonString(contact.finger));
                return;
            }
            for (const CandidateContact& other : grasp.contacts)
                if (c.ok() && other.finger == contact.finger)
                    c.fail(join(kp, "finger"), "finger " + jsonString(contact.finger) + " has two contacts in this grasp");
            contact.point = vec3(c, j, kp, "point", true, Range::Any, "m").value_or(Vec3::Zero());
            planarZero(c, contact.point, join(kp, "point"), {2}, false);
            if (const auto n = vec3(c, j, kp, "normal", false)) {
                const double length = n->norm();
                if (std::abs(length - 1.0) > 1e-3) {
                    c.fail(join(kp, "normal"), "expected a unit vector (length 1 within 0.001), found length "
                                                   + formatNumber(length));
                    return;
                }
                planarZero(c, *n, join(kp, "normal"), {2}, false);
                // Renormalise only what is visibly off, so that written normals read back unchanged.
                contact.normal = std::abs(length - 1.0) > 1e-12 ? Vec3(*n / length) : *n;
            }
            grasp.contacts.push_back(contact);
        }
        if (c.ok() && grasp.contacts.size() != t.fingers.size())
            c.fail(cp, "expected one contact for each of the " + std::to_string(t.fingers.size())
                           + " used fingers, found " + std::to_string(grasp.contacts.size()));
        t.grasps.push_back(std::move(grasp));
    }
}

void readProblem(Ctx& c, const Json& root, Task& t)
{
    const Json* problem = section(c, root, "", "problem", true);
    if (!problem)
        return;
    const std::string path = "problem";
    t.problem = static_cast<int>(integer(c, *problem, path, "type", 1, 1, 3, true));
    if (!c.ok())
        return;
    switch (t.problem) {
    case 1: {
        t.enumerateGrasps = boolean(c, *problem, path, "enumerate_grasps", false);
        const std::map<std::string, std::string> unused{
            {"region", "not used by problem 1 (it takes start_poses; a region belongs to problems 2 and 3)"},
            {"grasps", "not used when enumerate_grasps is true"},
            {"grasp_stride", "used only when enumerate_grasps is true"}};
        if (t.enumerateGrasps)
            checkKeys(c, *problem, path, {"type", "start_poses", "enumerate_grasps", "grasp_stride"}, unused);
        else
            checkKeys(c, *problem, path, {"type", "start_poses", "enumerate_grasps", "grasps"}, unused);
        readStartPoses(c, *problem, path, t);
        if (t.enumerateGrasps)
            t.graspStride = static_cast<int>(integer(c, *problem, path, "grasp_stride", 1, 1, 1'000'000));
        else
            readGrasps(c, *problem, path, t);
        break;
    }
    case 2: {
        const std::map<std::string, std::string> unused{
            {"start_poses", "not used by problem 2 (it samples start poses from the region)"},
            {"enumerate_grasps", "not used by problem 2 (it takes the given grasps; problem 3 enumerates)"},
            {"grasp_stride", "not used by problem 2 (it takes the given grasps; problem 3 enumerates)"}};
        checkKeys(c, *problem, path, {"type", "region", "grasps"}, unused);
        readRegion(c, *problem, path, t);
        readGrasps(c, *problem, path, t);
        break;
    }
    default: {
        const std::map<std::string, std::string> unused{
            {"start_poses", "not used by problem 3 (it samples start poses from the region)"},
            {"grasps", "not used by problem 3 (it enumerates grasps; give grasps to problem 2)"}};
        checkKeys(c, *problem, path, {"type", "region", "enumerate_grasps", "grasp_stride"}, unused);
        readRegion(c, *problem, path, t);
        t.enumerateGrasps = boolean(c, *problem, path, "enumerate_grasps", true);
        if (c.ok() && !t.enumerateGrasps)
            c.fail(join(path, "enumerate_grasps"), "problem 3 always enumerates grasps: expected true, found false");
        t.graspStride = static_cast<int>(integer(c, *problem, path, "grasp_stride", 1, 1, 1'000'000));
        break;
    }
    }
}

// ---------------------------------------------------------------------------------------------
// Writing: canonical text, fields in a fixed order.

using Fields = std::vector<std::pair<std::string, std::string>>;

std::string pad(int level)
{
    return std::string(static_cast<std::size_t>(2 * level), ' ');
}

std::string block(const Fields& fields, int level)
{
    if (fields.empty())
        return "{}";
    std::string s = "{\n";
    for (std::size_t i = 0; i < fields.size(); ++i) {
        s += pad(level + 1) + jsonString(fields[i].first) + ": " + fields[i].second;
        s += i + 1 < fields.size() ? ",\n" : "\n";
    }
    return s + pad(level) + "}";
}

std::string inlineObject(const Fields& fields)
{
    std::string s = "{";
    for (std::size_t i = 0; i < fields.size(); ++i)
        s += (i ? ", " : "") + jsonString(fields[i].first) + ": " + fields[i].second;
    return s + "}";
}

std::string blockArray(const std::vector<std::string>& items, int level)
{
    if (items.empty())
        return "[]";
    std::string s = "[\n";
    for (std::size_t i = 0; i < items.size(); ++i) {
        s += pad(level + 1) + items[i];
        s += i + 1 < items.size() ? ",\n" : "\n";
    }
    return s + pad(level) + "]";
}

std::string inlineArray(const std::vector<std::string>& items)
{
    std::string s = "[";
    for (std::size_t i = 0; i < items.size(); ++i)
        s += (i ? ", " : "") + items[i];
    return s + "]";
}

std::string vecText(const Vec3& v)
{
    return inlineArray({formatNumber(v.x()), formatNumber(v.y()), formatNumber(v.z())});
}

std::string degText(const Vec3& rad)
{
    return inlineArray({formatDegrees(rad.x()), formatDegrees(rad.y()), formatDegrees(rad.z())});
}

std::string rotationText(const Mat3& R)
{
    const auto d = formatRotationDegrees(R);
    return inlineArray({d[0], d[1], d[2]});
}

std::string boolText(bool b)
{
    return b ? "true" : "false";
}

// Relative to the task's folder when both share a folder below the root (a project tree), so
// that the tree can move; absolute otherwise (/opt/... from /home/...).
std::string pathText(const fs::path& p, const fs::path& folder)
{
    if (p.is_absolute() && folder.is_absolute()) {
        auto a = p.begin(), b = folder.begin();
        const bool sameTop = a != p.end() && b != folder.end() && *a == *b && ++a != p.end() && ++b != folder.end()
            && *a == *b;
        const fs::path rel = p.lexically_relative(folder);
        if (sameTop && !rel.empty())
            return jsonString(rel.generic_string());
    }
    return jsonString(p.generic_string());
}

std::string graspsText(const std::vector<CandidateGrasp>& grasps, int level)
{
    std::vector<std::string> items;
    for (const CandidateGrasp& g : grasps) {
        std::vector<std::string> contacts;
        for (const CandidateContact& k : g.contacts) {
            Fields f{{"finger", jsonString(k.finger)}, {"point", vecText(k.point)}};
            if (k.normal)
                f.emplace_back("normal", vecText(*k.normal));
            contacts.push_back(inlineObject(f));
        }
        items.push_back(block({{"name", jsonString(g.name)}, {"contacts", blockArray(contacts, level + 2)}}, level + 1));
    }
    return blockArray(items, level);
}

std::string regionText(const StartRegion& r, int level)
{
    Fields f{{"automatic", boolText(r.automatic)}};
    if (!r.automatic) {
        f.emplace_back("min", vecText(r.min));
        f.emplace_back("max", vecText(r.max));
    }
    f.emplace_back("step", vecText(r.step));
    f.emplace_back("rpy_min_deg", degText(r.rpyMin));
    f.emplace_back("rpy_max_deg", degText(r.rpyMax));
    f.emplace_back("rpy_step_deg", degText(r.rpyStep));
    f.emplace_back("orientation_rpy_deg", degText(r.orientation));
    return block(f, level);
}

} // namespace

// ---------------------------------------------------------------------------------------------

double degToRad(double deg)
{
    return deg * (kPi / 180.0);
}

double radToDeg(double rad)
{
    return rad * (180.0 / kPi);
}

std::string formatNumber(double v)
{
    if (v == 0.0)
        return "0";
    char buf[400];
    // Plain decimals read best in the range people type (0.0001, 20000); exponents outside it.
    const double a = std::abs(v);
    const auto format = a >= 1e-5 && a < 1e15 ? std::chars_format::fixed : std::chars_format::general;
    const auto r = std::to_chars(buf, buf + sizeof buf, v, format);
    return std::string(buf, r.ptr);
}

std::string formatDegrees(double rad)
{
    if (rad == 0.0)
        return "0";
    const double deg = radToDeg(rad);
    for (int p = 1; p <= 17; ++p) {
        const std::string s = withPrecision(deg, p);
        if (degToRad(parseDouble(s)) == rad)
            return formatNumber(parseDouble(s));
    }
    // No decimal near deg converts back exactly; look at the neighbouring doubles.
    double d = deg;
    for (int i = 0; i < 8; ++i) {
        d = std::nextafter(d, rad > degToRad(d) ? HUGE_VAL : -HUGE_VAL);
        if (degToRad(d) == rad)
            return formatNumber(d);
    }
    return formatNumber(deg);
}

std::array<std::string, 3> formatRotationDegrees(const Mat3& R)
{
    const Vec3 rpy = rpyFromRotation(R);
    const Vec3 deg(radToDeg(rpy.x()), radToDeg(rpy.y()), radToDeg(rpy.z()));
    for (int p = 1; p <= 17; ++p) {
        std::array<std::string, 3> s;
        Vec3 back;
        for (int i = 0; i < 3; ++i) {
            const double v = deg[i] == 0.0 ? 0.0 : parseDouble(withPrecision(deg[i], p));
            s[static_cast<std::size_t>(i)] = formatNumber(v);
            back[i] = degToRad(v);
        }
        if (rotationFromRpy(back) == R)
            return s;
    }
    return {formatNumber(deg.x()), formatNumber(deg.y()), formatNumber(deg.z())};
}

Expected<Task> parseTask(const std::string& json, const fs::path& fileForPaths)
{
    Ctx c;
    c.file = fileForPaths.string();
    std::error_code ec;
    const fs::path absolute = fileForPaths.empty() ? fs::current_path(ec) / "task.json" : fs::absolute(fileForPaths, ec);
    c.folder = absolute.lexically_normal().parent_path();

    auto parsed = detail::parseJsonDocument(json, {"a task file", 7});
    if (!parsed) {
        Error e = parsed.error();
        e.file = c.file;
        return std::unexpected(e);
    }
    const Json& root = *parsed;
    if (!root.is_object())
        return fail(c.file, "", "expected a JSON object at the top level, found " + describe(root));

    checkKeys(c, root, "",
              {"format", "version", "name", "description", "hand", "object", "motion", "load", "contact", "penalty",
               "problem", "planner"});
    if (c.error)
        return std::unexpected(*c.error);
    const std::string format = text(c, root, "", "format", true);
    if (c.ok() && format != kFormat)
        c.fail("format", "expected \"dexplan-task\", found " + jsonString(format));
    Task t;
    t.version = static_cast<int>(integer(c, root, "", "version", kVersion, 1, 1'000'000, true));
    if (c.ok() && t.version != kVersion)
        c.fail("version", "this file is version " + std::to_string(t.version) + "; this reader reads version "
                              + std::to_string(kVersion));
    t.name = text(c, root, "", "name", false);
    t.description = text(c, root, "", "description", false);
    if (c.error)
        return std::unexpected(*c.error);

    // The hand comes first: whether the task is planar decides what the other sections may say.
    readHand(c, root, t);
    readObject(c, root, t);
    readMotion(c, root, t);
    readLoad(c, root, t);
    readContact(c, root, t);
    readPenalty(c, root, t);
    readProblem(c, root, t);
    readPlanner(c, root, t);
    if (c.error)
        return std::unexpected(*c.error);
    return t;
}

Expected<Task> readTask(const fs::path& file)
{
    const std::string name = file.string();
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        return fail(name, "", fs::exists(file, ec) ? "not a regular file" : "task file not found");
    const std::uintmax_t bytes = fs::file_size(file, ec);
    if (ec)
        return fail(name, "", "cannot read the file size: " + ec.message());
    if (bytes > kMaxFileBytes)
        return fail(name, "", "task file is " + std::to_string(bytes >> 20) + " MiB; at most "
                                  + std::to_string(kMaxFileBytes >> 20) + " MiB expected");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return fail(name, "", std::string("cannot open the task file: ") + std::strerror(errno));
    std::string text(static_cast<std::size_t>(bytes), '\0');
    in.read(text.data(), static_cast<std::streamsize>(bytes));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in.bad())
        return fail(name, "", "cannot read the task file");
    if (text.empty())
        return fail(name, "", "task file is empty; expected a JSON object");
    return parseTask(text, file);
}

std::string taskToJson(const Task& t, const fs::path& fileForPaths)
{
    std::error_code ec;
    const fs::path absolute = fileForPaths.empty() ? fs::current_path(ec) / "task.json" : fs::absolute(fileForPaths, ec);
    const fs::path folder = absolute.lexically_normal().parent_path();

    std::vector<std::string> packages, fingers;
    for (const fs::path& p : t.packagePaths)
        packages.push_back(pathText(p, folder));
    for (const std::string& f : t.fingers)
        fingers.push_back(jsonString(f));
    const Fields hand{{"profile", pathText(t.handProfile, folder)},
                      {"package_paths", inlineArray(packages)},
                      {"fingers", inlineArray(fingers)},
                      {"planar", boolText(t.declaredPlanar)}};

    const ObjectSpec& o = t.object;
    Fields object{{"shape", jsonString(objectKindName(o.kind))}};
    switch (o.kind) {
    case ObjectKind::Mesh:
        object.emplace_back("file", pathText(o.mesh, folder));
        object.emplace_back("scale", (o.scale.array() == o.scale.x()).all() ? formatNumber(o.scale.x()) : vecText(o.scale));
        break;
    case ObjectKind::Box:
    case ObjectKind::Rectangle:
        object.emplace_back("size", vecText(o.size));
        break;
    case ObjectKind::Sphere:
        object.emplace_back("radius", formatNumber(o.radius));
        break;
    case ObjectKind::Cylinder:
        object.emplace_back("radius", formatNumber(o.radius));
        object.emplace_back("length", formatNumber(o.length));
        break;
    }
    if (o.mass > 0.0)
        object.emplace_back("mass", formatNumber(o.mass));
    object.emplace_back("density", formatNumber(o.density));
    if (o.centerOfMass)
        object.emplace_back("center_of_mass", vecText(*o.centerOfMass));
    object.emplace_back("spacing", formatNumber(o.spacing));
    object.emplace_back("max_points", std::to_string(o.maxPoints));

    std::vector<std::string> waypoints;
    waypoints.reserve(t.waypoints.size());
    for (const Motion& m : t.waypoints)
        waypoints.push_back(inlineObject({{"dp", vecText(m.dp)}, {"drpy_deg", rotationText(m.dR)}}));
    const Fields motion{{"waypoints", blockArray(waypoints, 2)}, {"via_points", std::to_string(t.viaPoints)}};

    const Fields load{{"force", vecText(t.forceExt)},
                      {"torque", vecText(t.torqueExt)},
                      {"weight", boolText(t.addWeight)},
                      {"gravity", formatNumber(t.gravity)}};

    Fields contact{{"mu", formatNumber(t.mu)}, {"cone_edges", std::to_string(t.coneEdges)}};
    if (t.torqueScale)
        contact.emplace_back("torque_scale", formatNumber(*t.torqueScale));
    contact.emplace_back("force_model", jsonString(forceModelName(t.forceModel)));

    const Fields penalty{{"lambda_q", formatNumber(t.lambdaQ)}, {"lambda_a", formatNumber(t.lambdaA)}};

    Fields problem{{"type", std::to_string(t.problem)}};
    if (t.problem == 1) {
        std::vector<std::string> poses;
        poses.reserve(t.startPoses.size());
        for (const Pose& X : t.startPoses)
            poses.push_back(inlineObject({{"position", vecText(X.translation())}, {"rpy_deg", rotationText(X.linear())}}));
        problem.emplace_back("start_poses", blockArray(poses, 2));
        problem.emplace_back("enumerate_grasps", boolText(t.enumerateGrasps));
        if (t.enumerateGrasps)
            problem.emplace_back("grasp_stride", std::to_string(t.graspStride));
        else
            problem.emplace_back("grasps", graspsText(t.grasps, 2));
    } else if (t.problem == 2) {
        problem.emplace_back("region", regionText(t.region, 2));
        problem.emplace_back("grasps", graspsText(t.grasps, 2));
    } else {
        problem.emplace_back("region", regionText(t.region, 2));
        problem.emplace_back("enumerate_grasps", boolText(t.enumerateGrasps));
        problem.emplace_back("grasp_stride", std::to_string(t.graspStride));
    }

    const Fields planner{{"map_resolution", formatNumber(t.mapResolution)},
                         {"top_k", std::to_string(t.topK)},
                         {"collision_tolerance", formatNumber(t.collisionTolerance)}};

    const Fields root{{"format", jsonString(kFormat)},
                      {"version", std::to_string(t.version)},
                      {"name", jsonString(t.name)},
                      {"description", jsonString(t.description)},
                      {"hand", block(hand, 1)},
                      {"object", block(object, 1)},
                      {"motion", block(motion, 1)},
                      {"load", block(load, 1)},
                      {"contact", block(contact, 1)},
                      {"penalty", block(penalty, 1)},
                      {"problem", block(problem, 1)},
                      {"planner", block(planner, 1)}};
    return block(root, 0) + "\n";
}

Expected<void> writeTask(const Task& task, const fs::path& file)
{
    const std::string name = file.string();
    const std::string text = taskToJson(task, file);
    fs::path temp = file;
    temp += ".tmp";
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out)
            return fail(name, "", "cannot write the task file: cannot create " + temp.string() + ": "
                                      + std::strerror(errno));
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temp, ignored);
            return fail(name, "", "cannot write the task file: writing " + temp.string() + " failed");
        }
    }
    std::error_code ec;
    fs::rename(temp, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        return fail(name, "", "cannot write the task file: " + ec.message());
    }
    return {};
}

} // namespace dexplan
