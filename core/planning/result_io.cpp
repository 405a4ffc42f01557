#include "core/planning/result_io.h"

#include "core/common/json_writer.h"
#include "core/planning/planner_internal.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <thread>
#include <unistd.h>

namespace dexplan {

namespace {

using nlohmann::json;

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

struct Reader {
    std::string file;
    std::string error;

    bool failAt(const std::string& place, const std::string& message)
    {
        if (error.empty())
            error = place + ": " + message;
        return false;
    }
    const json* field(const json& j, const std::string& key, const std::string& place)
    {
        if (!j.is_object() || !j.contains(key)) {
            failAt(place + "." + key, "missing");
            return nullptr;
        }
        return &j.at(key);
    }
    double number(const json& j, const std::string& key, const std::string& place, double fallback = 0.0)
    {
        const json* v = field(j, key, place);
        if (!v)
            return fallback;
        if (v->is_null())
            return std::numeric_limits<double>::infinity();
        if (!v->is_number()) {
            failAt(place + "." + key, "expected a number");
            return fallback;
        }
        return v->get<double>();
    }
    int integer(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_number_integer())
            return v ? (failAt(place + "." + key, "expected an integer"), 0) : 0;
        return v->get<int>();
    }
    long long integer64(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_number_integer())
            return v ? (failAt(place + "." + key, "expected an integer"), 0) : 0;
        return v->get<long long>();
    }
    std::string text(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_string())
            return v ? (failAt(place + "." + key, "expected a string"), std::string()) : std::string();
        return v->get<std::string>();
    }
    bool flag(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_boolean())
            return v ? (failAt(place + "." + key, "expected true or false"), false) : false;
        return v->get<bool>();
    }
    Vec3 vec3(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_array() || v->size() != 3 || !(*v)[0].is_number() || !(*v)[1].is_number() || !(*v)[2].is_number()) {
            if (v)
                failAt(place + "." + key, "expected an array of 3 numbers");
            return Vec3::Zero();
        }
        return Vec3((*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>());
    }
    Eigen::VectorXd vecN(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        if (!v || !v->is_array())
            return v ? (failAt(place + "." + key, "expected an array of numbers"), Eigen::VectorXd()) : Eigen::VectorXd();
        Eigen::VectorXd out(static_cast<Eigen::Index>(v->size()));
        for (std::size_t i = 0; i < v->size(); ++i) {
            if (!(*v)[i].is_number())
                return failAt(place + "." + key, "expected an array of numbers"), Eigen::VectorXd();
            out[static_cast<Eigen::Index>(i)] = (*v)[i].get<double>();
        }
        return out;
    }
    Mat3 mat3(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        Mat3 R = Mat3::Identity();
        if (!v || !v->is_array() || v->size() != 3)
            return v ? (failAt(place + "." + key, "expected 3 rows of 3 numbers"), R) : R;
        for (int r = 0; r < 3; ++r) {
            const json& row = (*v)[static_cast<std::size_t>(r)];
            if (!row.is_array() || row.size() != 3)
                return failAt(place + "." + key, "expected 3 rows of 3 numbers"), R;
            for (int c = 0; c < 3; ++c) {
                if (!row[static_cast<std::size_t>(c)].is_number())
                    return failAt(place + "." + key, "expected 3 rows of 3 numbers"), R;
                R(r, c) = row[static_cast<std::size_t>(c)].get<double>();
            }
        }
        return R;
    }
    PenaltyParts penalty(const json& j, const std::string& key, const std::string& place)
    {
        const json* v = field(j, key, place);
        PenaltyParts p;
        if (!v)
            return p;
        const std::string at = place + "." + key;
        p.q = number(*v, "q", at);
        p.a = number(*v, "a", at);
        p.fc = number(*v, "fc", at);
        p.tau = number(*v, "tau", at);
        return p;
    }
    Rejection rejection(const json& j, const std::string& key, const std::string& place)
    {
        const std::string id = text(j, key, place);
        for (int r = 0; r < kRejectionCount; ++r)
            if (id == rejectionId(static_cast<Rejection>(r)))
                return static_cast<Rejection>(r);
        if (error.empty())
            failAt(place + "." + key, "unknown rejection '" + id + "'");
        return Rejection::None;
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

/// The start poses rendered on a few threads (the bulk of a large result), each into its own
/// string; views[k] is pose k's text. The output does not depend on the thread count.
std::vector<std::string_view> renderPoses(const std::vector<StartPoseResult>& poses, std::vector<std::string>& texts)
{
    constexpr std::size_t kPerThreadMin = 20000;
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t parts = std::clamp<std::size_t>(poses.size() / kPerThreadMin, 1, std::min<std::size_t>(cores, 8));
    texts.assign(parts, std::string());
    std::vector<std::vector<std::size_t>> ends(parts);
    auto render = [&](std::size_t part) {
        const std::size_t from = poses.size() * part / parts, to = poses.size() * (part + 1) / parts;
        std::string& text = texts[part];
        text.reserve((to - from) * 700);
        for (std::size_t k = from; k < to; ++k) {
            JsonWriter w(text);
            writePose(w, poses[k]);
            ends[part].push_back(text.size());
        }
    };
    {
        std::vector<std::jthread> pool;
        for (std::size_t part = 1; part < parts; ++part)
            pool.emplace_back(render, part);
        render(0);
    }
    std::vector<std::string_view> views;
    views.reserve(poses.size());
    for (std::size_t part = 0; part < parts; ++part) {
        std::size_t begin = 0;
        for (const std::size_t end : ends[part]) {
            views.emplace_back(texts[part].data() + begin, end - begin);
            begin = end;
        }
    }
    return views;
}

} // namespace

std::string resultToJson(const PlanResult& r, bool includeTimings)
{
    // Streamed rather than built as a document: a result of 10⁵ start poses is written in a
    // fraction of the planning time. One start pose per line, one via point per line.
    std::string out;
    out.reserve(512 + r.poses.size() * 400 + r.candidates.size() * (1024 + static_cast<std::size_t>(r.viaPoints) * 600));
    JsonWriter w(out);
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
    {
        std::vector<std::string> texts;
        for (const std::string_view pose : renderPoses(r.poses, texts))
            w.rawValue(pose);
    }
    w.endArray();

    w.key("candidates").beginArray();
    int rank = 0;
    for (const CandidateResult& c : r.candidates) {
        w.beginObject();
        w.key("rank").value(c.valid() ? ++rank : 0);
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
    w.endArray();
    w.endObject();
    out += '\n';
    return out;
}

namespace {
Expected<PlanResult> parseResultJson(const json& j, const std::string& fileForErrors);
}

Expected<PlanResult> parseResult(const std::string& text, const std::string& fileForErrors)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        return fail(fileForErrors, "", std::string("not valid JSON: ") + e.what());
    } catch (const json::exception& e) {
        return fail(fileForErrors, "", std::string("not a usable JSON value: ") + e.what());
    }
    try {
        return parseResultJson(j, fileForErrors);
    } catch (const json::exception& e) {
        // A value of the wrong type deep inside (the field checks cover the common ones).
        return fail(fileForErrors, "", std::string("a value has the wrong type: ") + e.what());
    }
}

namespace {

Expected<PlanResult> parseResultJson(const json& j, const std::string& fileForErrors)
{
    Reader in{fileForErrors, {}};
    if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
        return fail(fileForErrors, "format", std::string("expected \"") + kFormat + "\"");
    if (in.integer(j, "version", "") != kVersion)
        return fail(fileForErrors, "version", "expected " + std::to_string(kVersion));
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
        if (const json* f = in.field(*p, "fingers", "parameters"); f && f->is_array())
            for (const json& name : *f)
                r.fingers.push_back(name.is_string() ? name.get<std::string>() : std::string());
    }
    r.maxQuality = in.number(j, "max_quality", "");
    r.bestPose = in.integer(j, "best_pose", "");
    if (const json* c = in.field(j, "counts", "")) {
        r.evaluations = in.integer64(*c, "evaluations", "counts");
        r.ikSolves = in.integer64(*c, "ik_solves", "counts");
        if (const json* b = in.field(*c, "by_reason", "counts"))
            for (int k = 0; k < kRejectionCount; ++k)
                if (b->contains(rejectionId(static_cast<Rejection>(k))))
                    r.rejections[static_cast<std::size_t>(k)] = (*b)[rejectionId(static_cast<Rejection>(k))].get<long long>();
    }
    if (j.contains("run")) {
        r.elapsedSeconds = in.number(j["run"], "elapsed_s", "run");
        r.threads = in.integer(j["run"], "threads", "run");
        r.qualityEvaluations = in.integer64(j["run"], "quality_evaluations", "run");
    }
    if (j.contains("warnings") && j["warnings"].is_array())
        for (const json& w : j["warnings"])
            r.warnings.push_back(w.is_string() ? w.get<std::string>() : std::string());

    const json* poses = in.field(j, "start_poses", "");
    if (poses && poses->is_array()) {
        for (std::size_t i = 0; i < poses->size(); ++i) {
            const json& o = (*poses)[i];
            const std::string at = "start_poses[" + std::to_string(i) + "]";
            StartPoseResult p;
            p.index = in.integer(o, "index", at);
            p.position = in.vec3(o, "position", at);
            p.X_HO = Pose::Identity();
            p.X_HO.linear() = in.mat3(o, "rotation", at);
            p.X_HO.translation() = p.position;
            p.rpy = rpyFromRotation(p.X_HO.linear());
            if (o.contains("grid_index"))
                p.gridIndex = o["grid_index"].get<std::array<int, 3>>();
            if (o.contains("orientation_index"))
                p.orientationIndex = o["orientation_index"].get<std::array<int, 3>>();
            p.evaluated = in.flag(o, "evaluated", at);
            const std::string set = in.text(o, "set", at);
            for (PoseSet s : {PoseSet::X, PoseSet::XReach, PoseSet::XFeas, PoseSet::XFinal})
                if (set == poseSetId(s))
                    p.set = s;
            p.bestPenalty = in.number(o, "best_p", at);
            p.bestCandidate = in.integer(o, "best_candidate", at);
            p.validCandidates = in.integer(o, "valid_candidates", at);
            p.evaluatedCandidates = in.integer(o, "evaluated_candidates", at);
            p.rejection = in.rejection(o, "rejection", at);
            p.rejectedAtVia = in.integer(o, "rejected_at_via", at);
            p.detail = in.text(o, "detail", at);
            r.poses.push_back(std::move(p));
        }
    }
    const json* cands = in.field(j, "candidates", "");
    if (cands && cands->is_array()) {
        for (std::size_t i = 0; i < cands->size(); ++i) {
            const json& o = (*cands)[i];
            const std::string at = "candidates[" + std::to_string(i) + "]";
            CandidateResult c;
            c.startPose = in.integer(o, "start_pose", at);
            c.grasp = in.integer(o, "grasp", at);
            c.name = in.text(o, "name", at);
            c.rejection = in.rejection(o, "rejection", at);
            c.rejectedAtVia = in.integer(o, "rejected_at_via", at);
            c.detail = in.text(o, "detail", at);
            c.qualityEpsilon = in.number(o, "quality", at);
            c.penaltyWithoutFc = in.number(o, "p_without_fc", at);
            c.parts = in.penalty(o, "parts", at);
            if (const json* cs = in.field(o, "contacts", at); cs && cs->is_array())
                for (std::size_t k = 0; k < cs->size(); ++k) {
                    const std::string cat = at + ".contacts[" + std::to_string(k) + "]";
                    GraspContact gc;
                    gc.finger = in.integer((*cs)[k], "finger_index", cat);
                    gc.shellIndex = in.integer((*cs)[k], "shell_index", cat);
                    gc.p_O = in.vec3((*cs)[k], "point", cat);
                    gc.n_O = in.vec3((*cs)[k], "normal", cat);
                    c.contacts.push_back(gc);
                }
            if (const json* vs = in.field(o, "via", at); vs && vs->is_array())
                for (std::size_t k = 0; k < vs->size(); ++k) {
                    const std::string vat = at + ".via[" + std::to_string(k) + "]";
                    const json& vo = (*vs)[k];
                    ViaPointResult v;
                    v.X_HO = Pose::Identity();
                    v.X_HO.translation() = in.vec3(vo, "position", vat);
                    v.X_HO.linear() = in.mat3(vo, "rotation", vat);
                    v.parts = in.penalty(vo, "parts", vat);
                    if (const json* fs = in.field(vo, "fingers", vat); fs && fs->is_array())
                        for (std::size_t f = 0; f < fs->size(); ++f) {
                            const std::string fat = vat + ".fingers[" + std::to_string(f) + "]";
                            FingerState s;
                            s.q = in.vecN((*fs)[f], "q", fat);
                            s.contact_H = in.vec3((*fs)[f], "contact", fat);
                            s.force_H = in.vec3((*fs)[f], "force", fat);
                            s.tau = in.vecN((*fs)[f], "tau", fat);
                            s.beta = in.number((*fs)[f], "beta", fat);
                            v.fingers.push_back(std::move(s));
                        }
                    c.via.push_back(std::move(v));
                }
            r.candidates.push_back(std::move(c));
        }
    }
    if (!in.error.empty()) {
        const auto colon = in.error.find(": ");
        std::string place = in.error.substr(0, colon);
        if (!place.empty() && place.front() == '.')
            place.erase(0, 1);
        return fail(fileForErrors, place, in.error.substr(colon + 2));
    }
    // Indices must point into the file's own lists.
    const auto poseCount = static_cast<int>(r.poses.size()), candidates = static_cast<int>(r.candidates.size());
    if (r.bestPose < -1 || r.bestPose >= poseCount)
        return fail(fileForErrors, "best_pose", fmt::format("expected -1 or an index below {}, found {}", poseCount, r.bestPose));
    for (int i = 0; i < poseCount; ++i) {
        const int b = r.poses[static_cast<std::size_t>(i)].bestCandidate;
        if (b < -1 || b >= candidates)
            return fail(fileForErrors, fmt::format("start_poses[{}].best_candidate", i),
                        fmt::format("expected -1 or an index below {}, found {}", candidates, b));
    }
    for (int i = 0; i < candidates; ++i) {
        const int p = r.candidates[static_cast<std::size_t>(i)].startPose;
        if (p < 0 || p >= poseCount)
            return fail(fileForErrors, fmt::format("candidates[{}].start_pose", i),
                        fmt::format("expected an index below {}, found {}", poseCount, p));
    }
    return r;
}

} // namespace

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
        out << resultToJson(result);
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
