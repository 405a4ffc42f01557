#include "core/planning/result_io.h"

#include "core/common/json_document.h"
#include "core/common/json_writer.h"
#include "core/common/utf8.h"
#include "core/planning/planner_internal.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <thread>
#include <unistd.h>

namespace dexplan {

namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFormat = "dexplan-result";
constexpr int kVersion = 1;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

using Layout = JsonWriter::Layout;

void vec(JsonWriter& w, std::string_view key, const Vec3& v)
{
    w.key(key).beginArray(Layout::Inline);
    w.value(v.x());
    w.value(v.y());
    w.value(v.z());
    w.endArray();
}

void vecX(JsonWriter& w, std::string_view key, const Eigen::VectorXd& v)
{
    w.key(key).beginArray(Layout::Inline);
    for (Eigen::Index i = 0; i < v.size(); ++i)
        w.value(v[i]);
    w.endArray();
}

void indices(JsonWriter& w, std::string_view key, const std::array<int, 3>& v)
{
    w.key(key).beginArray(Layout::Inline);
    for (const int i : v)
        w.value(i);
    w.endArray();
}

void rotation(JsonWriter& w, std::string_view key, const Mat3& R)
{
    w.key(key).beginArray(Layout::Inline);
    for (int i = 0; i < 3; ++i) {
        w.beginArray(Layout::Inline);
        for (int k = 0; k < 3; ++k)
            w.value(R(i, k));
        w.endArray();
    }
    w.endArray();
}

void parts(JsonWriter& w, std::string_view key, const PenaltyParts& p)
{
    w.key(key).beginObject(Layout::Inline);
    w.key("q").value(p.q);
    w.key("a").value(p.a);
    w.key("fc").value(p.fc);
    w.key("tau").value(p.tau);
    w.endObject();
}

// ---- reading ----

std::string join(const std::string& place, const std::string& key)
{
    return place.empty() ? key : place + "." + key;
}

std::string at(const std::string& place, std::size_t i)
{
    return place + "[" + std::to_string(i) + "]";
}

/// What a value is, for messages: "the string \"x\"", "an array of 2 values", "true", "3.5".
std::string describe(const json& j)
{
    switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::number_integer: return std::to_string(j.get<long long>());
    case json::value_t::number_unsigned: return std::to_string(j.get<unsigned long long>());
    case json::value_t::number_float: return fmt::format("{}", j.get<double>());
    case json::value_t::string: {
        std::string text = j.get<std::string>();
        if (text.size() > 40)
            text = text.substr(0, utf8Prefix(text, 37)) + "...";
        std::string quoted;
        JsonWriter::appendString(quoted, text);
        return "the string " + quoted;
    }
    case json::value_t::object: return "an object";
    case json::value_t::array:
        return j.empty() ? "an empty array" : "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " value" : " values");
    default: return "an unsupported value";
    }
}

/// Reads the fields of a result document; the first error wins, and readers return a default
/// after it. Places are field paths such as `start_poses[3].position[1]`.
struct Reader {
    std::optional<Error> error;

    bool failAt(const std::string& place, const std::string& message)
    {
        if (!error)
            error = Error{"", place, message};
        return false;
    }
    bool failFound(const std::string& place, const std::string& expected, const json& found)
    {
        return failAt(place, "expected " + expected + ", found " + describe(found));
    }
    /// j[key] of the object j (at place), or null after an error.
    const json* field(const json& j, const std::string& key, const std::string& place)
    {
        if (!j.is_object()) {
            failFound(place, "an object", j);
            return nullptr;
        }
        const auto it = j.find(key);
        if (it == j.end()) {
            failAt(join(place, key), "required field is missing");
            return nullptr;
        }
        return &*it;
    }
    /// A number, or infinity for null (a value that was not finite when written).
    double numberValue(const json& v, const std::string& place)
    {
        if (v.is_null())
            return std::numeric_limits<double>::infinity();
        if (!v.is_number())
            return failFound(place, "a number", v), 0.0;
        return v.get<double>();
    }
    double number(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        return v ? numberValue(*v, join(place, key)) : 0.0;
    }
    long long integerValue(const json& v, const std::string& place, long long lo, long long hi)
    {
        if (!v.is_number_integer())
            return failFound(place, "an integer", v), 0;
        if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
            return failAt(place, fmt::format("expected an integer from {} to {}, found {}", lo, hi, v.get<unsigned long long>())),
                   0;
        const long long n = v.get<long long>();
        if (n < lo || n > hi)
            return failAt(place, fmt::format("expected an integer from {} to {}, found {}", lo, hi, n)), 0;
        return n;
    }
    int integer(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        constexpr long long lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
        return v ? static_cast<int>(integerValue(*v, join(place, key), lo, hi)) : 0;
    }
    long long integer64(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        constexpr long long lo = std::numeric_limits<long long>::min(), hi = std::numeric_limits<long long>::max();
        return v ? integerValue(*v, join(place, key), lo, hi) : 0;
    }
    std::string textValue(const json& v, const std::string& place)
    {
        if (!v.is_string())
            return failFound(place, "a string", v), std::string();
        return v.get<std::string>();
    }
    std::string text(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        return v ? textValue(*v, join(place, key)) : std::string();
    }
    bool flag(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v)
            return false;
        if (!v->is_boolean())
            return failFound(join(place, key), "true or false", *v);
        return v->get<bool>();
    }
    /// j[key] as an array (of n values if n >= 0), or null after an error.
    const json* array(const json& j, const std::string& key, const std::string& place, int n, const std::string& expected)
    {
        const json* v = field(j, key, place);
        if (!v)
            return nullptr;
        if (!v->is_array() || (n >= 0 && v->size() != static_cast<std::size_t>(n))) {
            failFound(join(place, key), expected, *v);
            return nullptr;
        }
        return v;
    }
    Vec3 vec3(const json& j, const std::string& key, const std::string& place)
    {
        Vec3 out = Vec3::Zero();
        if (const json* v = array(j, key, place, 3, "an array of 3 numbers"))
            for (std::size_t i = 0; i < 3; ++i)
                out[static_cast<Eigen::Index>(i)] = numberValue((*v)[i], at(join(place, key), i));
        return out;
    }
    std::array<int, 3> indices3(const json& j, const std::string& key, const std::string& place)
    {
        std::array<int, 3> out{0, 0, 0};
        if (const json* v = array(j, key, place, 3, "an array of 3 integers"))
            for (std::size_t i = 0; i < 3; ++i)
                out[i] = static_cast<int>(integerValue((*v)[i], at(join(place, key), i), 0, std::numeric_limits<int>::max()));
        return out;
    }
    Eigen::VectorXd vecN(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = array(j, key, place, -1, "an array of numbers");
        if (!v)
            return {};
        Eigen::VectorXd out(static_cast<Eigen::Index>(v->size()));
        for (std::size_t i = 0; i < v->size(); ++i)
            out[static_cast<Eigen::Index>(i)] = numberValue((*v)[i], at(join(place, key), i));
        return out;
    }
    Mat3 mat3(const json& j, const std::string& key, const std::string& place)
    {
        Mat3 R = Mat3::Identity();
        const json* v = array(j, key, place, 3, "3 rows of 3 numbers");
        if (!v)
            return R;
        for (std::size_t r = 0; r < 3; ++r) {
            const json& row = (*v)[r];
            const std::string rowPlace = at(join(place, key), r);
            if (!row.is_array() || row.size() != 3) {
                failFound(rowPlace, "a row of 3 numbers", row);
                return R;
            }
            for (std::size_t c = 0; c < 3; ++c)
                R(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = numberValue(row[c], at(rowPlace, c));
        }
        return R;
    }
    PenaltyParts penalty(const json& j, const std::string& key, const std::string& place)
    {
        PenaltyParts p;
        const json* v = field(j, key, place);
        if (!v)
            return p;
        const std::string within = join(place, key);
        p.q = number(*v, "q", within);
        p.a = number(*v, "a", within);
        p.fc = number(*v, "fc", within);
        p.tau = number(*v, "tau", within);
        return p;
    }
    Rejection rejection(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v)
            return Rejection::None;
        std::string ids;
        for (int r = 0; r < kRejectionCount; ++r) {
            if (v->is_string() && v->get<std::string>() == rejectionId(static_cast<Rejection>(r)))
                return static_cast<Rejection>(r);
            ids += fmt::format("{}\"{}\"", r == 0 ? "" : ", ", rejectionId(static_cast<Rejection>(r)));
        }
        failFound(join(place, key), "one of " + ids, *v);
        return Rejection::None;
    }
    PoseSet poseSet(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v)
            return PoseSet::X;
        std::string ids;
        for (PoseSet s : {PoseSet::X, PoseSet::XReach, PoseSet::XFeas, PoseSet::XFinal}) {
            if (v->is_string() && v->get<std::string>() == poseSetId(s))
                return s;
            ids += fmt::format("{}\"{}\"", ids.empty() ? "" : ", ", poseSetId(s));
        }
        failFound(join(place, key), "one of " + ids, *v);
        return PoseSet::X;
    }
    std::vector<std::string> texts(const json& j, const std::string& key, const std::string& place)
    {
        std::vector<std::string> out;
        if (const json* v = array(j, key, place, -1, "an array of strings"))
            for (std::size_t i = 0; i < v->size(); ++i)
                out.push_back(textValue((*v)[i], at(join(place, key), i)));
        return out;
    }
};

} // namespace

namespace {

/// One start pose, on one line.
void writePose(JsonWriter& w, const StartPoseResult& p)
{
    w.beginObject(Layout::Inline);
    w.key("index").value(p.index);
    vec(w, "position", p.position);
    vec(w, "rpy_deg", p.rpy * kDeg);
    rotation(w, "rotation", p.X_HO.linear());
    indices(w, "grid_index", p.gridIndex);
    indices(w, "orientation_index", p.orientationIndex);
    w.key("evaluated").value(p.evaluated);
    w.key("set").value(poseSetId(p.set));
    w.key("best_p").value(p.bestPenalty); // null when none is valid
    w.key("best_candidate").value(p.bestCandidate);
    w.key("valid_candidates").value(p.validCandidates);
    w.key("evaluated_candidates").value(p.evaluatedCandidates);
    w.key("rejection").value(rejectionId(p.rejection));
    w.key("rejected_at_via").value(p.rejectedAtVia);
    w.key("detail").value(p.detail);
    w.endObject();
}

/// Renders items [0, count) with render(writer, k), a slice of a block of `block` items on each
/// of a few threads, each writer nested baseDepth deep, and hands each item's text to place() in
/// order. Blocks bound the memory (a few MB of text each: the texts are reused from block to
/// block); the output does not depend on the thread count.
template <class Render, class Place>
void renderInOrder(std::size_t count, std::size_t block, int baseDepth, std::size_t minPerThread, const Render& render,
                   const Place& place)
{
    const std::size_t kBlock = std::max<std::size_t>(1, block);
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t maxThreads = std::min<std::size_t>(cores, 8);
    std::vector<std::string> texts(maxThreads);
    std::vector<std::vector<std::size_t>> ends(maxThreads);
    for (std::size_t from = 0; from < count; from += kBlock) {
        const std::size_t to = std::min(count, from + kBlock);
        const std::size_t parts = std::clamp<std::size_t>((to - from) / std::max<std::size_t>(1, minPerThread), 1, maxThreads);
        auto work = [&](std::size_t part) {
            std::string& text = texts[part];
            text.clear();
            ends[part].clear();
            for (std::size_t k = from + (to - from) * part / parts; k < from + (to - from) * (part + 1) / parts; ++k) {
                JsonWriter w(text, 1, baseDepth);
                render(w, k);
                ends[part].push_back(text.size());
            }
        };
        {
            std::vector<std::jthread> pool;
            for (std::size_t part = 1; part < parts; ++part)
                pool.emplace_back(work, part);
            work(0);
        }
        for (std::size_t part = 0; part < parts; ++part) {
            std::size_t begin = 0;
            for (const std::size_t end : ends[part]) {
                place(std::string_view(texts[part].data() + begin, end - begin));
                begin = end;
            }
        }
    }
}

/// One candidate, its via points one per line; rank as reported (0 if not valid).
void writeCandidate(JsonWriter& w, const PlanResult& r, const CandidateResult& c, int rank)
{
    w.beginObject();
    w.key("rank").value(rank);
    w.key("start_pose").value(c.startPose);
    w.key("grasp").value(c.grasp);
    w.key("name").value(c.name);
    w.key("valid").value(c.valid());
    w.key("rejection").value(rejectionId(c.rejection));
    w.key("rejected_at_via").value(c.rejectedAtVia);
    w.key("detail").value(c.detail);
    w.key("quality").value(c.qualityEpsilon);
    if (c.valid())
        w.key("p").value(c.penalty());
    else
        w.key("p").null();
    w.key("p_without_fc").value(c.penaltyWithoutFc);
    parts(w, "parts", c.parts);
    w.key("contacts").beginArray();
    for (std::size_t slot = 0; slot < c.contacts.size(); ++slot) {
        const GraspContact& gc = c.contacts[slot];
        w.beginObject(Layout::Inline);
        w.key("finger").value(slot < r.fingers.size() ? r.fingers[slot] : std::string());
        w.key("finger_index").value(gc.finger);
        w.key("shell_index").value(gc.shellIndex);
        vec(w, "point", gc.p_O);
        vec(w, "normal", gc.n_O);
        w.endObject();
    }
    w.endArray();
    w.key("via").beginArray();
    for (const ViaPointResult& v : c.via) {
        w.beginObject(Layout::Inline);
        vec(w, "position", v.X_HO.translation());
        rotation(w, "rotation", v.X_HO.linear());
        parts(w, "parts", v.parts);
        w.key("fingers").beginArray();
        for (const FingerState& f : v.fingers) {
            w.beginObject();
            vecX(w, "q", f.q);
            vec(w, "contact", f.contact_H);
            vec(w, "force", f.force_H);
            vecX(w, "tau", f.tau);
            w.key("beta").value(f.beta);
            w.endObject();
        }
        w.endArray();
        w.endObject();
    }
    w.endArray();
    w.endObject();
}

} // namespace

namespace {

/// The result file into out, handing it to flush(out) whenever it has grown past a few MB (flush
/// empties it) and once at the end. Streamed rather than built as a document: a result of 10⁵
/// start poses is written in a fraction of the planning time. One start pose per line, one via
/// point per line.
template <class Flush>
void renderResult(const PlanResult& r, bool includeTimings, std::string& out, const Flush& flush)
{
    constexpr std::size_t kFlushBytes = 4 << 20;
    JsonWriter w(out);
    auto place = [&](std::string_view item) {
        w.rawValue(item);
        if (out.size() >= kFlushBytes)
            flush(out);
    };
    w.beginObject();
    w.key("format").value(kFormat);
    w.key("version").value(kVersion);
    w.key("problem").value(r.problem);
    w.key("partial").value(r.partial);
    w.key("planar").value(r.planar);
    w.key("shard").value(r.shard);
    w.key("total_start_poses").value(r.totalStartPoses);
    w.key("parameters").beginObject();
    w.key("mu").value(r.mu);
    w.key("cone_edges").value(r.coneEdges);
    w.key("torque_scale").value(r.torqueScale);
    w.key("lambda_q").value(r.lambdaQ);
    w.key("lambda_a").value(r.lambdaA);
    w.key("force_model").value(r.forceModel);
    w.key("via_points").value(r.viaPoints);
    w.key("top_k").value(r.topK);
    w.key("fingers").beginArray(Layout::Inline);
    for (const std::string& f : r.fingers)
        w.value(f);
    w.endArray();
    w.endObject();
    w.key("max_quality").value(r.maxQuality);
    w.key("best_pose").value(r.bestPose);
    w.key("counts").beginObject();
    w.key("evaluations").value(r.evaluations);
    w.key("ik_solves").value(r.ikSolves);
    w.key("by_reason").beginObject(Layout::Inline);
    for (int k = 0; k < kRejectionCount; ++k)
        w.key(rejectionId(static_cast<Rejection>(k))).value(r.rejections[static_cast<std::size_t>(k)]);
    w.endObject();
    w.endObject();
    if (includeTimings) {
        w.key("run").beginObject();
        w.key("elapsed_s").value(r.elapsedSeconds);
        w.key("threads").value(r.threads);
        w.key("quality_evaluations").value(r.qualityEvaluations);
        w.endObject();
    }
    w.key("warnings").beginArray();
    for (const std::string& message : r.warnings)
        w.value(message);
    w.endArray();

    w.key("start_poses").beginArray();
    // About 600 bytes a pose and 15 kB a candidate of 10 via points: blocks of some 8 MB.
    renderInOrder(r.poses.size(), 16384, 2, 2000, [&](JsonWriter& pw, std::size_t k) { writePose(pw, r.poses[k]); }, place);
    w.endArray();

    w.key("candidates").beginArray();
    // Ranks count the valid candidates in order.
    std::vector<int> ranks(r.candidates.size(), 0);
    int rank = 0;
    for (std::size_t k = 0; k < r.candidates.size(); ++k)
        ranks[k] = r.candidates[k].valid() ? ++rank : 0;
    renderInOrder(
        r.candidates.size(), 512, 2, 64,
        [&](JsonWriter& cw, std::size_t k) { writeCandidate(cw, r, r.candidates[k], ranks[k]); }, place);
    w.endArray();
    w.endObject();
    out += '\n';
    flush(out);
}

} // namespace

std::string resultToJson(const PlanResult& r, bool includeTimings)
{
    std::string out;
    std::string whole;
    renderResult(r, includeTimings, out, [&whole](std::string& part) {
        whole += part;
        part.clear();
    });
    return whole;
}

bool writeResultJson(const PlanResult& r, std::ostream& stream, bool includeTimings)
{
    // The text is rendered here (and on the render threads) while a writer thread hands the
    // finished chunks of a few MB to the stream; at most kQueued wait, which bounds the memory.
    constexpr std::size_t kQueued = 4;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<std::string> queue;
    bool rendered = false;
    std::jthread writer([&] {
        for (;;) {
            std::string chunk;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return !queue.empty() || rendered; });
                if (queue.empty())
                    return;
                chunk = std::move(queue.front());
                queue.pop_front();
            }
            changed.notify_all();
            stream.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        }
    });
    std::string out;
    renderResult(r, includeTimings, out, [&](std::string& part) {
        {
            std::unique_lock lock(mutex);
            changed.wait(lock, [&] { return queue.size() < kQueued; });
            queue.push_back(std::move(part));
        }
        changed.notify_all();
        part = std::string();
    });
    {
        std::lock_guard lock(mutex);
        rendered = true;
    }
    changed.notify_all();
    writer.join();
    return static_cast<bool>(stream);
}

namespace {

/// The result in a parsed document; errors name no file.
Expected<PlanResult> readResultDocument(const json& j)
{
    if (!j.is_object())
        return fail("", "", "expected a JSON object at the top level, found " + describe(j));
    Reader in;
    const std::string format = in.text(j, "format", "");
    if (in.error)
        return std::unexpected(*in.error);
    if (format != kFormat)
        return fail("", "format", fmt::format("expected \"{}\", found {}", kFormat, describe(j["format"])));
    const int version = in.integer(j, "version", "");
    if (in.error)
        return std::unexpected(*in.error);
    if (version != kVersion)
        return fail("", "version", fmt::format("this file is version {}; this reader reads version {}", version, kVersion));
    PlanResult r;
    r.problem = in.integer(j, "problem", "");
    r.partial = in.flag(j, "partial", "");
    r.planar = in.flag(j, "planar", "");
    r.shard = in.text(j, "shard", "");
    r.totalStartPoses = in.integer64(j, "total_start_poses", "");
    if (const json* p = in.field(j, "parameters", "")) {
        r.mu = in.number(*p, "mu", "parameters");
        r.coneEdges = in.integer(*p, "cone_edges", "parameters");
        r.torqueScale = in.number(*p, "torque_scale", "parameters");
        r.lambdaQ = in.number(*p, "lambda_q", "parameters");
        r.lambdaA = in.number(*p, "lambda_a", "parameters");
        r.forceModel = in.text(*p, "force_model", "parameters");
        r.viaPoints = in.integer(*p, "via_points", "parameters");
        r.topK = in.integer(*p, "top_k", "parameters");
        r.fingers = in.texts(*p, "fingers", "parameters");
    }
    r.maxQuality = in.number(j, "max_quality", "");
    r.bestPose = in.integer(j, "best_pose", "");
    if (const json* c = in.field(j, "counts", "")) {
        r.evaluations = in.integer64(*c, "evaluations", "counts");
        r.ikSolves = in.integer64(*c, "ik_solves", "counts");
        if (const json* b = in.field(*c, "by_reason", "counts"))
            for (int k = 0; k < kRejectionCount; ++k) {
                const char* id = rejectionId(static_cast<Rejection>(k));
                if (b->is_object() && b->contains(id))
                    r.rejections[static_cast<std::size_t>(k)] = in.integer64(*b, id, "counts.by_reason");
            }
    }
    if (j.contains("run")) {
        r.elapsedSeconds = in.number(j["run"], "elapsed_s", "run");
        r.threads = in.integer(j["run"], "threads", "run");
        r.qualityEvaluations = in.integer64(j["run"], "quality_evaluations", "run");
    }
    if (j.contains("warnings"))
        r.warnings = in.texts(j, "warnings", "");

    if (const json* poses = in.array(j, "start_poses", "", -1, "an array of start poses")) {
        for (std::size_t i = 0; i < poses->size() && !in.error; ++i) {
            const json& o = (*poses)[i];
            const std::string place = at("start_poses", i);
            StartPoseResult p;
            p.index = in.integer(o, "index", place);
            p.position = in.vec3(o, "position", place);
            p.X_HO = Pose::Identity();
            p.X_HO.linear() = in.mat3(o, "rotation", place);
            p.X_HO.translation() = p.position;
            p.rpy = rpyFromRotation(p.X_HO.linear());
            if (o.is_object() && o.contains("grid_index"))
                p.gridIndex = in.indices3(o, "grid_index", place);
            if (o.is_object() && o.contains("orientation_index"))
                p.orientationIndex = in.indices3(o, "orientation_index", place);
            p.evaluated = in.flag(o, "evaluated", place);
            p.set = in.poseSet(o, "set", place);
            p.bestPenalty = in.number(o, "best_p", place);
            p.bestCandidate = in.integer(o, "best_candidate", place);
            p.validCandidates = in.integer(o, "valid_candidates", place);
            p.evaluatedCandidates = in.integer(o, "evaluated_candidates", place);
            p.rejection = in.rejection(o, "rejection", place);
            p.rejectedAtVia = in.integer(o, "rejected_at_via", place);
            p.detail = in.text(o, "detail", place);
            r.poses.push_back(std::move(p));
        }
    }
    if (const json* cands = in.array(j, "candidates", "", -1, "an array of candidates")) {
        for (std::size_t i = 0; i < cands->size() && !in.error; ++i) {
            const json& o = (*cands)[i];
            const std::string place = at("candidates", i);
            CandidateResult c;
            c.startPose = in.integer(o, "start_pose", place);
            c.grasp = in.integer(o, "grasp", place);
            c.name = in.text(o, "name", place);
            c.rejection = in.rejection(o, "rejection", place);
            c.rejectedAtVia = in.integer(o, "rejected_at_via", place);
            c.detail = in.text(o, "detail", place);
            c.qualityEpsilon = in.number(o, "quality", place);
            c.penaltyWithoutFc = in.number(o, "p_without_fc", place);
            c.parts = in.penalty(o, "parts", place);
            if (const json* cs = in.array(o, "contacts", place, -1, "an array of contacts"))
                for (std::size_t k = 0; k < cs->size(); ++k) {
                    const std::string cat = at(join(place, "contacts"), k);
                    GraspContact gc;
                    gc.finger = in.integer((*cs)[k], "finger_index", cat);
                    gc.shellIndex = in.integer((*cs)[k], "shell_index", cat);
                    gc.p_O = in.vec3((*cs)[k], "point", cat);
                    gc.n_O = in.vec3((*cs)[k], "normal", cat);
                    c.contacts.push_back(gc);
                }
            if (const json* vs = in.array(o, "via", place, -1, "an array of via points"))
                for (std::size_t k = 0; k < vs->size(); ++k) {
                    const std::string vat = at(join(place, "via"), k);
                    const json& vo = (*vs)[k];
                    ViaPointResult v;
                    v.X_HO = Pose::Identity();
                    v.X_HO.translation() = in.vec3(vo, "position", vat);
                    v.X_HO.linear() = in.mat3(vo, "rotation", vat);
                    v.parts = in.penalty(vo, "parts", vat);
                    if (const json* fs = in.array(vo, "fingers", vat, -1, "an array of finger states"))
                        for (std::size_t f = 0; f < fs->size(); ++f) {
                            const std::string fat = at(join(vat, "fingers"), f);
                            FingerState st;
                            st.q = in.vecN((*fs)[f], "q", fat);
                            st.contact_H = in.vec3((*fs)[f], "contact", fat);
                            st.force_H = in.vec3((*fs)[f], "force", fat);
                            st.tau = in.vecN((*fs)[f], "tau", fat);
                            st.beta = in.number((*fs)[f], "beta", fat);
                            v.fingers.push_back(std::move(st));
                        }
                    c.via.push_back(std::move(v));
                }
            r.candidates.push_back(std::move(c));
        }
    }
    if (in.error)
        return std::unexpected(*in.error);
    // Indices must point into the file's own lists.
    const auto poseCount = static_cast<int>(r.poses.size()), candidates = static_cast<int>(r.candidates.size());
    if (r.bestPose < -1 || r.bestPose >= poseCount)
        return fail("", "best_pose", fmt::format("expected -1 or an index below {}, found {}", poseCount, r.bestPose));
    for (int i = 0; i < poseCount; ++i) {
        const int b = r.poses[static_cast<std::size_t>(i)].bestCandidate;
        if (b < -1 || b >= candidates)
            return fail("", fmt::format("start_poses[{}].best_candidate", i),
                        fmt::format("expected -1 or an index below {}, found {}", candidates, b));
    }
    for (int i = 0; i < candidates; ++i) {
        const int p = r.candidates[static_cast<std::size_t>(i)].startPose;
        if (p < 0 || p >= poseCount)
            return fail("", fmt::format("candidates[{}].start_pose", i),
                        fmt::format("expected an index below {}, found {}", poseCount, p));
    }
    return r;
}

} // namespace

Expected<PlanResult> parseResult(const std::string& text, const std::string& fileForErrors)
{
    auto named = [&fileForErrors](Error e) {
        e.file = fileForErrors;
        return std::unexpected(std::move(e));
    };
    if (text.empty())
        return fail(fileForErrors, "", "result file is empty; expected a JSON object");
    auto document = detail::parseJsonDocument(text, {"a result file", 8});
    if (!document)
        return named(document.error());
    try {
        auto result = readResultDocument(*document);
        if (!result)
            return named(result.error());
        return result;
    } catch (const json::exception& e) {
        // The reader checks every type it converts: a last line, not a path taken.
        std::string what = e.what();
        if (const std::size_t close = what.find("] "); close != std::string::npos)
            what.erase(0, close + 2);
        return fail(fileForErrors, "", "unexpected value: " + what);
    }
}

Expected<PlanResult> readResult(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return fail(file.string(), "", "cannot open the result file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseResult(text.str(), file.string());
}

Expected<void> writeResult(const PlanResult& result, const std::filesystem::path& file)
{
    const std::filesystem::path temp = file.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out)
            return fail(file.string(), "", "cannot write the result file (is the folder writable?)");
        writeResultJson(result, out);
        out.flush();
        if (!out) {
            std::error_code ec;
            std::filesystem::remove(temp, ec);
            return fail(file.string(), "", "writing the result file failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temp, file, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        return fail(file.string(), "", "cannot replace the result file: " + ec.message());
    }
    return {};
}

std::string startPosesToCsv(const PlanResult& r)
{
    std::ostringstream out;
    out.precision(10);
    out << "index,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,set,best_p,best_grasp,valid_candidates,rejection,rejected_at_via\n";
    for (const StartPoseResult& p : r.poses) {
        out << p.index << ',' << p.position.x() << ',' << p.position.y() << ',' << p.position.z() << ','
            << p.rpy.x() * kDeg << ',' << p.rpy.y() * kDeg << ',' << p.rpy.z() * kDeg << ',' << poseSetId(p.set) << ',';
        if (std::isfinite(p.bestPenalty))
            out << p.bestPenalty;
        out << ',';
        if (p.bestCandidate >= 0)
            out << '"' << r.candidates[static_cast<std::size_t>(p.bestCandidate)].name << '"';
        out << ',' << p.validCandidates << ',' << rejectionId(p.rejection) << ',' << p.rejectedAtVia << '\n';
    }
    return out.str();
}

Expected<PlanResult> mergeResults(const std::vector<PlanResult>& shards, int topK)
{
    if (shards.empty())
        return fail("", "", "nothing to merge");
    const PlanResult& first = shards.front();
    PlanResult r;
    r.problem = first.problem;
    r.planar = first.planar;
    r.mu = first.mu;
    r.coneEdges = first.coneEdges;
    r.torqueScale = first.torqueScale;
    r.lambdaQ = first.lambdaQ;
    r.lambdaA = first.lambdaA;
    r.forceModel = first.forceModel;
    r.viaPoints = first.viaPoints;
    r.topK = topK >= 0 ? topK : first.topK;
    topK = r.topK;
    r.fingers = first.fingers;
    r.totalStartPoses = first.totalStartPoses;
    std::vector<std::string> seen;
    for (std::size_t s = 0; s < shards.size(); ++s) {
        const PlanResult& p = shards[s];
        if (p.problem != r.problem || p.mu != r.mu || p.coneEdges != r.coneEdges || p.viaPoints != r.viaPoints
            || p.fingers != r.fingers || p.forceModel != r.forceModel || p.totalStartPoses != r.totalStartPoses)
            return fail("", "shard " + p.shard, "this slice comes from a different task or settings");
        if (std::find(seen.begin(), seen.end(), p.shard) != seen.end())
            return fail("", "shard " + p.shard, "this slice is given twice");
        seen.push_back(p.shard);
        r.partial = r.partial || p.partial;
        r.evaluations += p.evaluations;
        r.ikSolves += p.ikSolves;
        r.qualityEvaluations += p.qualityEvaluations;
        r.elapsedSeconds += p.elapsedSeconds;
        r.threads = std::max(r.threads, p.threads);
        for (int k = 0; k < kRejectionCount; ++k)
            r.rejections[static_cast<std::size_t>(k)] += p.rejections[static_cast<std::size_t>(k)];
        for (const std::string& w : p.warnings)
            if (std::find(r.warnings.begin(), r.warnings.end(), w) == r.warnings.end())
                r.warnings.push_back(w);
    }
    // Poses in index order; candidates re-pointed to the merged pose list.
    std::vector<std::pair<int, std::pair<std::size_t, std::size_t>>> order;
    for (std::size_t s = 0; s < shards.size(); ++s)
        for (std::size_t i = 0; i < shards[s].poses.size(); ++i)
            order.push_back({shards[s].poses[i].index, {s, i}});
    std::sort(order.begin(), order.end());
    std::vector<std::vector<int>> where(shards.size());
    for (std::size_t s = 0; s < shards.size(); ++s)
        where[s].assign(shards[s].poses.size(), -1);
    for (const auto& [index, at] : order) {
        if (!r.poses.empty() && r.poses.back().index == index)
            return fail("", "start pose " + std::to_string(index), "the slices overlap");
        where[at.first][at.second] = static_cast<int>(r.poses.size());
        r.poses.push_back(shards[at.first].poses[at.second]);
    }
    if (static_cast<long long>(r.poses.size()) != r.totalStartPoses)
        r.warnings.push_back("the merged slices cover " + std::to_string(r.poses.size()) + " of "
                             + std::to_string(r.totalStartPoses) + " start poses");
    std::vector<CandidateResult> candidates;
    for (std::size_t s = 0; s < shards.size(); ++s)
        for (const CandidateResult& c : shards[s].candidates) {
            CandidateResult m = c;
            m.startPose = where[s][static_cast<std::size_t>(c.startPose)];
            m.parts.fc = 0.0;
            candidates.push_back(std::move(m));
        }
    // Keep the candidates in pose order, as a single run produces them.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const CandidateResult& a, const CandidateResult& b) { return a.startPose < b.startPose; });
    detail::finish(r.viaPoints, candidates, r, topK, r.problem == 1 && !candidates.empty() && candidates.front().grasp >= 0,
                   false);
    return r;
}

} // namespace dexplan
