#include "core/planning/result_io.h"

#include "core/planning/planner_internal.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace dexplan {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kFormat = "dexplan-result";
constexpr int kVersion = 1;
constexpr double kDeg = 180.0 / 3.14159265358979323846;

ordered_json vec(const Vec3& v)
{
    return ordered_json::array({v.x(), v.y(), v.z()});
}

ordered_json vecX(const Eigen::VectorXd& v)
{
    ordered_json a = ordered_json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(v[i]);
    return a;
}

ordered_json rotation(const Mat3& R)
{
    ordered_json rows = ordered_json::array();
    for (int i = 0; i < 3; ++i)
        rows.push_back(ordered_json::array({R(i, 0), R(i, 1), R(i, 2)}));
    return rows;
}

ordered_json parts(const PenaltyParts& p)
{
    return ordered_json{{"q", p.q}, {"a", p.a}, {"fc", p.fc}, {"tau", p.tau}};
}

ordered_json finiteOrNull(double v)
{
    return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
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

std::string resultToJson(const PlanResult& r, bool includeTimings)
{
    ordered_json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["problem"] = r.problem;
    j["partial"] = r.partial;
    j["planar"] = r.planar;
    j["shard"] = r.shard;
    j["total_start_poses"] = r.totalStartPoses;
    ordered_json fingers = ordered_json::array();
    for (const std::string& f : r.fingers)
        fingers.push_back(f);
    j["parameters"] = ordered_json{{"mu", r.mu},
                                   {"cone_edges", r.coneEdges},
                                   {"torque_scale", r.torqueScale},
                                   {"lambda_q", r.lambdaQ},
                                   {"lambda_a", r.lambdaA},
                                   {"force_model", r.forceModel},
                                   {"via_points", r.viaPoints},
                                   {"top_k", r.topK},
                                   {"fingers", fingers}};
    j["max_quality"] = r.maxQuality;
    j["best_pose"] = r.bestPose;
    ordered_json rejections;
    for (int k = 0; k < kRejectionCount; ++k)
        rejections[rejectionId(static_cast<Rejection>(k))] = r.rejections[static_cast<std::size_t>(k)];
    j["counts"] = ordered_json{{"evaluations", r.evaluations}, {"ik_solves", r.ikSolves}, {"by_reason", rejections}};
    if (includeTimings)
        j["run"] = ordered_json{{"elapsed_s", r.elapsedSeconds},
                                {"threads", r.threads},
                                {"quality_evaluations", r.qualityEvaluations}};
    j["warnings"] = r.warnings;

    ordered_json poses = ordered_json::array();
    for (const StartPoseResult& p : r.poses) {
        ordered_json o;
        o["index"] = p.index;
        o["position"] = vec(p.position);
        o["rpy_deg"] = vec(p.rpy * kDeg);
        o["rotation"] = rotation(p.X_HO.linear());
        o["grid_index"] = p.gridIndex;
        o["orientation_index"] = p.orientationIndex;
        o["evaluated"] = p.evaluated;
        o["set"] = poseSetId(p.set);
        o["best_p"] = finiteOrNull(p.bestPenalty);
        o["best_candidate"] = p.bestCandidate;
        o["valid_candidates"] = p.validCandidates;
        o["evaluated_candidates"] = p.evaluatedCandidates;
        o["rejection"] = rejectionId(p.rejection);
        o["rejected_at_via"] = p.rejectedAtVia;
        o["detail"] = p.detail;
        poses.push_back(std::move(o));
    }
    j["start_poses"] = std::move(poses);

    ordered_json candidates = ordered_json::array();
    int rank = 0;
    for (const CandidateResult& c : r.candidates) {
        ordered_json o;
        o["rank"] = c.valid() ? ++rank : 0;
        o["start_pose"] = c.startPose;
        o["grasp"] = c.grasp;
        o["name"] = c.name;
        o["valid"] = c.valid();
        o["rejection"] = rejectionId(c.rejection);
        o["rejected_at_via"] = c.rejectedAtVia;
        o["detail"] = c.detail;
        o["quality"] = c.qualityEpsilon;
        o["p"] = c.valid() ? ordered_json(c.penalty()) : ordered_json(nullptr);
        o["p_without_fc"] = c.penaltyWithoutFc;
        o["parts"] = parts(c.parts);
        ordered_json contacts = ordered_json::array();
        for (const GraspContact& gc : c.contacts) {
            const std::size_t slot = static_cast<std::size_t>(&gc - c.contacts.data());
            contacts.push_back(ordered_json{{"finger", slot < r.fingers.size() ? r.fingers[slot] : std::string()},
                                            {"finger_index", gc.finger},
                                            {"shell_index", gc.shellIndex},
                                            {"point", vec(gc.p_O)},
                                            {"normal", vec(gc.n_O)}});
        }
        o["contacts"] = std::move(contacts);
        ordered_json via = ordered_json::array();
        for (const ViaPointResult& v : c.via) {
            ordered_json vo;
            vo["position"] = vec(v.X_HO.translation());
            vo["rotation"] = rotation(v.X_HO.linear());
            vo["parts"] = parts(v.parts);
            ordered_json fs = ordered_json::array();
            for (const FingerState& f : v.fingers)
                fs.push_back(ordered_json{{"q", vecX(f.q)},
                                          {"contact", vec(f.contact_H)},
                                          {"force", vec(f.force_H)},
                                          {"tau", vecX(f.tau)},
                                          {"beta", f.beta}});
            vo["fingers"] = std::move(fs);
            via.push_back(std::move(vo));
        }
        o["via"] = std::move(via);
        candidates.push_back(std::move(o));
    }
    j["candidates"] = std::move(candidates);
    return j.dump(1) + "\n";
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
