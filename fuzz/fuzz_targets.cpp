#include "fuzz/fuzz_targets.h"

#include "core/kinematics/finger_kinematics.h"
#include "core/model/hand_model.h"
#include "core/model/hand_profile.h"
#include "core/model/hand_urdf.h"
#include "core/model/mesh_loader.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/result_io.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <system_error>
#include <unistd.h>

namespace dexplan::fuzz {

namespace fs = std::filesystem;

namespace {

/// A private folder for the files the loaders need, removed when the process ends normally.
class Scratch {
public:
    Scratch()
    {
        std::string pattern = (fs::temp_directory_path() / "dexplan-fuzz-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
            std::abort(); // no scratch folder: nothing can be fuzzed
        m_dir = pattern;
        m_owner = ::getpid();
        write(m_dir / "hand.profile.json", R"({
  "format": "dexplan-hand-profile",
  "version": 1,
  "name": "fuzz",
  "urdf": "hand.urdf",
  "planar": true,
  "palm_links": ["palm"],
  "fingers": [
    {"name": "left", "tip_link": "left_distal", "tip_center": [1, 0, 0], "tip_radius": 0.001,
     "pad_normal": [0, -1, 0], "contact_angle_deg": 180},
    {"name": "right", "tip_link": "right_distal", "tip_center": [1, 0, 0], "tip_radius": 0.001,
     "pad_normal": [0, 1, 0], "contact_angle_deg": 180}
  ]
}
)");
    }
    ~Scratch()
    {
        // A forked child (the regression test runs each input in one) leaves the folder to its parent.
        if (::getpid() != m_owner)
            return;
        std::error_code ec;
        fs::remove_all(m_dir, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;

    const fs::path& dir() const { return m_dir; }

    static void write(const fs::path& file, std::string_view bytes)
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }

private:
    fs::path m_dir;
    pid_t m_owner = 0;
};

const Scratch& scratch()
{
    static const Scratch s;
    return s;
}

std::string missingMessage(const Error& e, const char* reader)
{
    return e.message.empty() ? std::string(reader) + " failed without saying why: " + e.toString() : std::string();
}

} // namespace

std::string taskInput(std::string_view bytes)
{
    const fs::path file = "/fuzz/tasks/task.json";
    const Expected<Task> task = parseTask(std::string(bytes), file);
    if (!task)
        return missingMessage(task.error(), "parseTask");
    if (task->startPoseCount() > kMaxStartPoses)
        return "parseTask accepted a task with more than kMaxStartPoses start poses";
    // The canonical JSON reads back equal (task.h promises parseTask(taskToJson(t, f), f) == t).
    const std::string canonical = taskToJson(*task, file);
    const Expected<Task> back = parseTask(canonical, file);
    if (!back)
        return "the canonical JSON of an accepted task is refused: " + back.error().toString() + "\n" + canonical;
    if (!(*back == *task))
        return "the canonical JSON of an accepted task reads back different:\n" + canonical;
    if (taskToJson(*back, file) != canonical)
        return "the canonical JSON is not stable:\n" + canonical;
    return {};
}

std::string handProfileInput(std::string_view bytes)
{
    const Expected<HandProfile> profile = parseHandProfile(bytes, "/fuzz/hands", "/fuzz/hands/fuzz.profile.json");
    if (!profile)
        return missingMessage(profile.error(), "parseHandProfile");
    for (const FingerProfile& f : profile->fingers) {
        if (!(f.tipRadius > 0.0) || !std::isfinite(f.tipRadius))
            return "accepted finger '" + f.name + "' with a tip radius that is not a positive number";
        if (!f.tipCenter_L.allFinite())
            return "accepted finger '" + f.name + "' with a non-finite tip centre";
        if (!f.padNormal_L.allFinite() || std::abs(f.padNormal_L.norm() - 1.0) > 1e-9)
            return "accepted finger '" + f.name + "' with a pad normal that is not a unit vector";
        if (!(f.contactAngle >= 0.0 && f.contactAngle <= std::numbers::pi + 1e-12))
            return "accepted finger '" + f.name + "' with a contact angle outside [0, pi]";
    }
    for (const auto& [joint, value] : profile->baseJointValues)
        if (!std::isfinite(value))
            return "accepted a non-finite value for base joint '" + joint + "'";
    return {};
}

std::string urdfInput(std::string_view bytes)
{
    const std::string text(bytes);
    const Expected<detail::UrdfDocument> doc = detail::parseUrdf(text, "fuzz.urdf");
    if (!doc) {
        if (const std::string m = missingMessage(doc.error(), "parseUrdf"); !m.empty())
            return m;
    } else if (!doc->model) {
        return "parseUrdf succeeded without a model";
    }

    const Scratch& s = scratch();
    Scratch::write(s.dir() / "hand.urdf", text);
    const Expected<HandModel> hand = HandModel::load(s.dir() / "hand.profile.json");
    if (!hand)
        return missingMessage(hand.error(), "HandModel::load");
    for (const Finger& f : hand->fingers()) {
        for (const FingerDof& d : f.dofs) {
            if (!(d.lower <= d.upper))
                return "accepted joint '" + d.joint + "' with lower > upper (or NaN)";
            if (!(d.effort > 0.0) || !std::isfinite(d.effort))
                return "accepted joint '" + d.joint + "' with an effort that is not a positive number";
        }
        if (!f.X_HB.matrix().allFinite())
            return "finger '" + f.name + "' has a non-finite base pose";
        const Eigen::VectorXd mid = f.middle();
        if (!mid.allFinite())
            continue; // unbounded prismatic ranges have no middle
        const FingertipState tip = fingertip(f, mid);
        if (!tip.center.allFinite() || !tip.padNormal.allFinite())
            return "finger '" + f.name + "' has a non-finite fingertip at the middle of its joint ranges";
    }
    return {};
}

std::string meshInput(std::string_view bytes)
{
    if (bytes.empty())
        return {};
    static constexpr std::array<const char*, 4> kExtensions{".stl", ".obj", ".ply", ".dae"};
    const fs::path file = scratch().dir() / (std::string("mesh") + kExtensions[static_cast<unsigned char>(bytes[0]) % 4]);
    Scratch::write(file, bytes.substr(1));
    const Expected<TriangleMesh> mesh = loadMesh(file);
    std::error_code ec;
    fs::remove(file, ec);
    if (!mesh)
        return missingMessage(mesh.error(), "loadMesh");
    if (mesh->triangles.empty())
        return "loadMesh returned a mesh without triangles";
    const int vertices = static_cast<int>(mesh->vertices.size());
    for (const Vec3& v : mesh->vertices)
        if (!v.allFinite())
            return "loadMesh returned a non-finite vertex";
    for (const Eigen::Vector3i& t : mesh->triangles)
        if ((t.array() < 0).any() || (t.array() >= vertices).any())
            return "loadMesh returned a triangle index out of range";

    // The object made of it: repair, mass, point shell and collision geometry.
    ObjectSpec spec;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = file;
    spec.mass = 0.1;
    const double extent = mesh->bounds().sizes().maxCoeff();
    spec.spacing = std::isfinite(extent) && extent > 0.0 ? extent / 8.0 : 0.01;
    spec.maxPoints = 500;
    const Expected<ObjectModel> object = ObjectModel::fromMesh(*mesh, spec);
    if (!object)
        return missingMessage(object.error(), "ObjectModel::fromMesh");
    const PointShell& shell = object->shell();
    if (shell.points.size() != shell.normals.size())
        return "the point shell has a different number of points and normals";
    for (std::size_t i = 0; i < shell.points.size(); ++i)
        if (!shell.points[i].allFinite() || !shell.normals[i].allFinite())
            return "the point shell has a non-finite point or normal";
    return {};
}

std::string resultInput(std::string_view bytes)
{
    const Expected<PlanResult> result = parseResult(std::string(bytes), "fuzz.json");
    if (!result)
        return missingMessage(result.error(), "parseResult");
    // Indices into the result's own lists are what the result models and the CSV writer follow.
    const long long poses = static_cast<long long>(result->poses.size());
    const long long candidates = static_cast<long long>(result->candidates.size());
    if (result->bestPose < -1 || result->bestPose >= poses)
        return "parseResult accepted best_pose " + std::to_string(result->bestPose) + " with " + std::to_string(poses)
            + " start poses";
    for (const StartPoseResult& p : result->poses)
        if (p.bestCandidate < -1 || p.bestCandidate >= candidates)
            return "parseResult accepted best_candidate " + std::to_string(p.bestCandidate) + " with "
                + std::to_string(candidates) + " candidates";
    for (const CandidateResult& c : result->candidates)
        if (c.startPose < 0 || c.startPose >= poses)
            return "parseResult accepted a candidate of start_pose " + std::to_string(c.startPose) + " with "
                + std::to_string(poses) + " start poses";
    const std::string once = resultToJson(*result);
    const Expected<PlanResult> back = parseResult(once, "again.json");
    if (!back)
        return "the JSON of an accepted result is refused: " + back.error().toString();
    if (resultToJson(*back) != once)
        return "the JSON of an accepted result does not read back the same";
    (void)startPosesToCsv(*result);
    (void)mergeResults({*result});
    return {};
}

Body bodyByName(std::string_view name)
{
    if (name == "task")
        return taskInput;
    if (name == "hand_profile")
        return handProfileInput;
    if (name == "urdf")
        return urdfInput;
    if (name == "mesh")
        return meshInput;
    if (name == "result")
        return resultInput;
    return nullptr;
}

} // namespace dexplan::fuzz
