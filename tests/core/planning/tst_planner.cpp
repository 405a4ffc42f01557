// The planner end to end on reduced instances of the paper's three problems: the fast path
// against the reference evaluator, determinism over threads and slices, and the physics of the
// reported via points.

#include "core/kinematics/finger_kinematics.h"
#include "core/maps/workspace_map.h"
#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task.h"
#include "core/planning/planner.h"
#include "core/planning/result_io.h"
#include "core/planning/start_poses.h"

#include <QTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <thread>

using namespace dexplan;

namespace {

const std::filesystem::path kTasks = std::filesystem::path(DEXPLAN_SAMPLES_DIR) / "tasks";

/// A sample task, reduced so that the reference evaluator finishes quickly.
Task reducedTask(const std::string& name)
{
    auto task = readTask(kTasks / name);
    if (!task)
        qFatal("%s", task.error().toString().c_str());
    Task t = *task;
    if (t.problem == 2) {
        // A 3 × 2 × 2 block of the paper's box around its best region, four orientations.
        t.region.min = Vec3(0.044, 0.060, 0.173);
        t.region.max = Vec3(0.054, 0.065, 0.178);
        t.region.rpyMin = Vec3(0, -10 * M_PI / 180, -10 * M_PI / 180);
        t.region.rpyMax = Vec3(0, 0, 0);
        t.region.rpyStep = Vec3(0, 10 * M_PI / 180, 10 * M_PI / 180);
        t.mapResolution = std::max(t.mapResolution, 0.004);
    }
    if (t.problem == 3 && !t.planar()) {
        // Four start positions near the sample's best, every 12th shell point, three via points.
        t.region.min = Vec3(0.044, 0.060, 0.173);
        t.region.max = Vec3(0.054, 0.060, 0.183);
        t.graspStride = std::max(t.graspStride, 12);
        t.viaPoints = std::min(t.viaPoints, 3);
        t.mapResolution = std::max(t.mapResolution, 0.004);
    }
    if (t.problem == 3 && t.planar()) {
        t.region.step = Vec3(0.25, 0.25, 0.0);
        t.object.spacing = std::max(t.object.spacing, 0.05);
        t.viaPoints = std::min(t.viaPoints, 6);
    }
    return t;
}

struct Planned {
    LoadedTask loaded;
    std::shared_ptr<const HandMaps> maps;
};

Planned prepare(const Task& task)
{
    auto loaded = loadTask(task);
    if (!loaded)
        qFatal("%s", loaded.error().toString().c_str());
    Planned p{std::move(*loaded), nullptr};
    auto maps = prepareMaps(p.loaded, PlanOptions{}, StopCondition{}, {});
    if (!maps)
        qFatal("%s", maps.error().toString().c_str());
    p.maps = *maps;
    return p;
}

PlanResult run(const Planned& p, PlanOptions options)
{
    auto r = plan(p.loaded, *p.maps, options, StopCondition{}, {});
    if (!r)
        qFatal("%s", r.error().toString().c_str());
    return *r;
}

} // namespace

class TestPlanner : public QObject {
    Q_OBJECT
private slots:
    void fastEqualsReference_data();
    void fastEqualsReference();
    void deterministicOverThreads_data();
    void deterministicOverThreads();
    void shardsMergeIntoOneRun();
    void resultFileRoundTrip();
    void resultReaderNamesThePlace_data();
    void resultReaderNamesThePlace();
    void viaPointsAreInEquilibrium();
    void problem1MatchesThePaper();
    void penaltiesFollowTheEquations();
    void frictionModelKeepsForcesInTheCones();
    void automaticRegionFollowsTheWorkspace();
    void cancelGivesPartialResult();
    void estimateRefusesHugeSearches();
    void automaticRegionCountedBeforeTheMaps();
    void refusedBeforeTheMaps_data();
    void refusedBeforeTheMaps();
    void suggestedMapResolutionFits();
    void loadTaskNamesTheFields_data();
    void loadTaskNamesTheFields();
};

void TestPlanner::fastEqualsReference_data()
{
    QTest::addColumn<QString>("task");
    QTest::newRow("problem 1, 2-D") << "paper_problem1_2d.json";
    QTest::newRow("problem 2, DLR/HIT II") << "paper_problem2_dlr.json";
    QTest::newRow("problem 3, 2-D") << "paper_problem3_2d.json";
    QTest::newRow("problem 3, spatial, DLR/HIT II") << "dlr_problem3_sphere.json";
}

void TestPlanner::fastEqualsReference()
{
    QFETCH(QString, task);
    const Planned p = prepare(reducedTask(task.toStdString()));
    PlanOptions fast;
    fast.threads = 2;
    PlanOptions reference;
    reference.reference = true;
    const PlanResult a = run(p, fast);
    const PlanResult b = run(p, reference);

    QCOMPARE(a.poses.size(), b.poses.size());
    QCOMPARE(a.maxQuality, b.maxQuality);
    QCOMPARE(a.bestPose, b.bestPose);
    int finals = 0;
    for (std::size_t i = 0; i < a.poses.size(); ++i) {
        QCOMPARE(poseSetId(a.poses[i].set), poseSetId(b.poses[i].set));
        QCOMPARE(a.poses[i].validCandidates, b.poses[i].validCandidates);
        if (std::isfinite(a.poses[i].bestPenalty)) {
            QCOMPARE(a.poses[i].bestPenalty, b.poses[i].bestPenalty);
            ++finals;
        } else {
            QVERIFY(!std::isfinite(b.poses[i].bestPenalty));
        }
    }
    // The ranked valid candidates agree in order, name and score.
    std::vector<const CandidateResult*> va, vb;
    for (const auto& c : a.candidates)
        if (c.valid())
            va.push_back(&c);
    for (const auto& c : b.candidates)
        if (c.valid())
            vb.push_back(&c);
    QCOMPARE(va.size(), vb.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
        QCOMPARE(va[i]->name, vb[i]->name);
        QCOMPARE(va[i]->startPose, vb[i]->startPose);
        QCOMPARE(va[i]->penalty(), vb[i]->penalty());
    }
    QVERIFY2(finals > 0, "the reduced instance should have at least one valid start pose");
}

void TestPlanner::deterministicOverThreads_data()
{
    fastEqualsReference_data();
}

void TestPlanner::deterministicOverThreads()
{
    QFETCH(QString, task);
    const Planned p = prepare(reducedTask(task.toStdString()));
    PlanOptions one;
    one.threads = 1;
    PlanOptions two;
    two.threads = 2;
    const std::string a = resultToJson(run(p, one), false);
    const std::string b = resultToJson(run(p, two), false);
    QCOMPARE(a, b);
    QCOMPARE(resultToJson(run(p, two), false), b);
}

void TestPlanner::shardsMergeIntoOneRun()
{
    const Planned p = prepare(reducedTask("paper_problem3_2d.json"));
    const PlanResult whole = run(p, PlanOptions{});
    std::vector<PlanResult> slices;
    for (int k = 0; k < 3; ++k) {
        PlanOptions o;
        o.shardIndex = k;
        o.shardCount = 3;
        PlanResult s = run(p, o);
        // Through the file format, as a cluster job would.
        auto back = parseResult(resultToJson(s), "slice");
        QVERIFY2(back.has_value(), back ? "" : back.error().toString().c_str());
        slices.push_back(std::move(*back));
    }
    auto merged = mergeResults(slices);
    QVERIFY2(merged.has_value(), merged ? "" : merged.error().toString().c_str());
    const std::string a = resultToJson(*merged, false), b = resultToJson(whole, false);
    if (a != b) {
        std::ofstream("merged.json") << a;
        std::ofstream("whole.json") << b;
    }
    QVERIFY2(a == b, "merged.json and whole.json differ (written to the working folder)");
}

void TestPlanner::resultFileRoundTrip()
{
    const Planned p = prepare(reducedTask("paper_problem1_2d.json"));
    const PlanResult r = run(p, PlanOptions{});
    const std::string text = resultToJson(r);
    auto back = parseResult(text, "result.json");
    QVERIFY2(back.has_value(), back ? "" : back.error().toString().c_str());
    QCOMPARE(resultToJson(*back), text);

    auto broken = parseResult(R"({"format": "dexplan-result", "version": 1, "problem": "one"})", "bad.json");
    QVERIFY(!broken.has_value());
    QCOMPARE(QString::fromStdString(broken.error().toString()),
             QString("bad.json: problem: expected an integer, found the string \"one\""));
}

void TestPlanner::resultReaderNamesThePlace_data()
{
    // A result file with one defect; the error names its place (a field path, or the line and
    // column of a syntax error) and what it found.
    QTest::addColumn<QString>("path");     // where a value is replaced, e.g. start_poses/1/position/2
    QTest::addColumn<QString>("value");    // the JSON put there; empty: removed, or the text changed there
    QTest::addColumn<QString>("expected"); // the error after "bad.json: "
    QTest::newRow("a string for a number") << "start_poses/1/position/2" << "\"a\""
                                           << "start_poses[1].position[2]: expected a number, found the string \"a\"";
    QTest::newRow("a fraction for an index") << "candidates/0/contacts/1/shell_index" << "1.5"
                                             << "candidates[0].contacts[1].shell_index: expected an integer, found 1.5";
    QTest::newRow("an index beyond int") << "best_pose" << "4294967296"
                                         << "best_pose: expected an integer from -2147483648 to 2147483647, found 4294967296";
    QTest::newRow("an unknown rejection") << "candidates/0/rejection" << "\"bogus\""
                                          << "candidates[0].rejection: expected one of \"valid\", \"palm-collision\", "
                                             "\"unreachable\", \"infeasible-normal\", \"finger-collision\", "
                                             "\"finger-finger-collision\", \"not-force-closure\", \"force-infeasible\", "
                                             "\"torque-limit\", \"stopped\", found the string \"bogus\"";
    QTest::newRow("an unknown set") << "start_poses/0/set" << "\"X_all\""
                                    << "start_poses[0].set: expected one of \"X\", \"X_reach\", \"X_feas\", \"X_final\", "
                                       "found the string \"X_all\"";
    QTest::newRow("a number for a finger name") << "parameters/fingers/1" << "7"
                                                << "parameters.fingers[1]: expected a string, found 7";
    QTest::newRow("a short rotation row") << "start_poses/0/rotation/1" << "[1, 0]"
                                          << "start_poses[0].rotation[1]: expected a row of 3 numbers, found an array of 2 values";
    QTest::newRow("counts not an object") << "counts" << "[]" << "counts: expected an object, found an empty array";
    QTest::newRow("a missing field") << "start_poses/0/detail" << "" << "start_poses[0].detail: required field is missing";
    QTest::newRow("a field twice") << "format" << ""
                                   << "format: duplicate field (a field may appear once in an object)";
    // {at}: the line and column of the byte marked in the changed text (the comma too many, the
    // number's last digit).
    QTest::newRow("a comma too many") << "version" << ""
                                      << "{at}: JSON syntax error in object key: unexpected ','; expected string literal";
    QTest::newRow("a number too large") << "max_quality" << ""
                                        << "max_quality: expected a finite number, found 1e999 (out of range, at {at})";
}

void TestPlanner::resultReaderNamesThePlace()
{
    QFETCH(QString, path);
    QFETCH(QString, value);
    QFETCH(QString, expected);
    static const std::string good = resultToJson(run(prepare(reducedTask("paper_problem1_2d.json")), PlanOptions{}));
    QVERIFY(parseResult(good, "good.json").has_value());
    std::string text = good;
    std::size_t marked = std::string::npos;
    // The text as the writer lays it out, with one change; the offset of the change.
    auto replaceFirst = [&text](const std::string& from, const std::string& to) {
        const std::size_t at = text.find(from);
        if (at != std::string::npos)
            text.replace(at, from.size(), to);
        return at;
    };
    if (!value.isEmpty()) {
        // Follow the path through the document and replace the value at its end.
        nlohmann::ordered_json doc = nlohmann::ordered_json::parse(good);
        doc[nlohmann::ordered_json::json_pointer("/" + path.toStdString())] = nlohmann::ordered_json::parse(value.toStdString());
        text = doc.dump(1);
    } else if (path == "start_poses/0/detail") {
        nlohmann::ordered_json doc = nlohmann::ordered_json::parse(good);
        QCOMPARE(doc["start_poses"][0].erase("detail"), std::size_t(1));
        text = doc.dump(1);
    } else if (path == "format") {
        QVERIFY(replaceFirst("\"format\": \"dexplan-result\",", "\"format\": \"dexplan-result\", \"format\": \"x\",")
                != std::string::npos);
    } else if (path == "version") {
        const std::string version = "\"version\": 1,";
        const std::size_t at = replaceFirst(version, version + ",");
        QVERIFY(at != std::string::npos);
        marked = at + version.size();
    } else {
        const std::size_t at = text.find("\"max_quality\": ");
        QVERIFY(at != std::string::npos);
        text.replace(at, text.find(',', at) - at, "\"max_quality\": 1e999");
        marked = text.find("1e999", at) + 4;
    }
    if (marked != std::string::npos) {
        const std::size_t lineStart = text.rfind('\n', marked) + 1; // 0 on the first line
        const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(marked), '\n') + 1;
        expected.replace("{at}", QString("line %1, column %2").arg(line).arg(marked - lineStart + 1));
    }
    const auto r = parseResult(text, "bad.json");
    QVERIFY2(!r.has_value(), text.substr(0, 400).c_str());
    QCOMPARE(QString::fromStdString(r.error().toString()), "bad.json: " + expected);
}

void TestPlanner::viaPointsAreInEquilibrium()
{
    const Planned p = prepare(reducedTask("paper_problem1_2d.json"));
    const PlanResult r = run(p, PlanOptions{});
    const Task& task = *p.loaded.task;
    const Vec3 fExt = task.externalForce(p.loaded.object->mass());
    int checked = 0;
    for (const CandidateResult& c : r.candidates) {
        if (!c.valid())
            continue;
        QCOMPARE(static_cast<int>(c.via.size()), r.viaPoints);
        double sum = 0.0;
        for (const ViaPointResult& v : c.via) {
            Vec3 force = fExt, torque = task.torqueExt;
            for (std::size_t i = 0; i < v.fingers.size(); ++i) {
                const FingerState& fs = v.fingers[i];
                force += fs.force_H;
                torque += (fs.contact_H - v.X_HO.translation()).cross(fs.force_H);
                // τ = Jᵀ f with the contact point's Jacobian on the tip link.
                const Finger& finger = p.loaded.hand->fingers()[static_cast<std::size_t>(p.loaded.fingers[i])];
                const FingertipState tip = fingertip(finger, fs.q);
                const Eigen::MatrixXd J = tip.Jc - (Eigen::Matrix3d() << 0, -(fs.contact_H - tip.center).z(),
                                                    (fs.contact_H - tip.center).y(), (fs.contact_H - tip.center).z(), 0,
                                                    -(fs.contact_H - tip.center).x(), -(fs.contact_H - tip.center).y(),
                                                    (fs.contact_H - tip.center).x(), 0)
                                                       .finished()
                        * tip.Jw;
                QVERIFY((J.transpose() * fs.force_H - fs.tau).norm() < 1e-9);
                // The fingertip centre sits on the contact's normal at its radius.
                QVERIFY(std::abs((fs.contact_H - tip.center).norm() - finger.tipRadius) < 1e-6);
            }
            QVERIFY2(force.norm() < 1e-8, qPrintable(QString::number(force.norm())));
            if (r.planar)
                QVERIFY(std::abs(torque.z()) < 1e-8);
            else
                QVERIFY(torque.norm() < 1e-8);
            sum += v.parts.total();
        }
        QVERIFY(std::abs(sum - c.penalty()) < 1e-9);
        ++checked;
    }
    QVERIFY(checked > 0);
}

void TestPlanner::problem1MatchesThePaper()
{
    // Every start pose at y = 0.5 collides with the palm during the downward motion.
    const Planned p = prepare(reducedTask("paper_problem1_2d.json"));
    const PlanResult r = run(p, PlanOptions{});
    int palm = 0;
    for (const StartPoseResult& pose : r.poses) {
        if (std::abs(pose.position.y() - 0.5) < 1e-9) {
            QVERIFY(pose.set != PoseSet::XFinal);
            ++palm;
        }
    }
    QCOMPARE(palm, 3);
    for (const CandidateResult& c : r.candidates) {
        const StartPoseResult& pose = r.poses[static_cast<std::size_t>(c.startPose)];
        if (std::abs(pose.position.y() - 0.5) < 1e-9) {
            QVERIFY(!c.valid());
        }
        if (c.valid()) {
            QVERIFY(c.parts.q >= 0 && c.parts.a >= 0 && c.parts.fc >= 0 && c.parts.tau >= 0);
            QVERIFY(c.parts.fc <= r.viaPoints + 1e-12);
        }
    }
}

void TestPlanner::penaltiesFollowTheEquations()
{
    // Every reported part recomputed by hand from the via-point states, eqs. (1), (2), (5), (8)–(10).
    const Planned p = prepare(reducedTask("paper_problem1_2d.json"));
    const PlanResult r = run(p, PlanOptions{});
    const Task& task = *p.loaded.task;
    const double theta = std::atan(task.mu);
    int totalDofs = 0;
    for (int f : p.loaded.fingers)
        totalDofs += p.loaded.hand->fingers()[static_cast<std::size_t>(f)].dofCount();
    const double n = static_cast<double>(p.loaded.fingers.size());
    int checked = 0;
    for (const CandidateResult& c : r.candidates) {
        if (!c.valid())
            continue;
        for (const ViaPointResult& v : c.via) {
            double pq = 0, pa = 0, ptau = 0;
            for (std::size_t i = 0; i < v.fingers.size(); ++i) {
                const Finger& f = p.loaded.hand->fingers()[static_cast<std::size_t>(p.loaded.fingers[i])];
                const FingerState& s = v.fingers[i];
                double worst = 0;
                for (int j = 0; j < f.dofCount(); ++j) {
                    const FingerDof& d = f.dofs[static_cast<std::size_t>(j)];
                    pq += std::exp(task.lambdaQ * (d.lower - s.q[j])) + std::exp(task.lambdaQ * (s.q[j] - d.upper));
                    worst = std::max(worst, std::abs(s.tau[j]) / d.effort);
                }
                QVERIFY(worst <= 1.0);
                ptau += worst;
                pa += std::exp(task.lambdaA * (s.beta - f.contactAngle - theta));
                QVERIFY(s.beta <= f.contactAngle + theta + 1e-9);
            }
            QVERIFY(std::abs(v.parts.q - pq / totalDofs) < 1e-12);
            QVERIFY(std::abs(v.parts.a - pa / n) < 1e-12);
            QVERIFY(std::abs(v.parts.tau - ptau / n) < 1e-9);
            QVERIFY(std::abs(v.parts.fc - (r.maxQuality - c.qualityEpsilon) / r.maxQuality) < 1e-12);
        }
        ++checked;
    }
    QVERIFY(checked > 0);
}

void TestPlanner::frictionModelKeepsForcesInTheCones()
{
    Task t = reducedTask("paper_problem1_2d.json");
    t.forceModel = ForceModel::Friction;
    const Planned p = prepare(t);
    const PlanResult r = run(p, PlanOptions{});
    QCOMPARE(QString::fromStdString(r.forceModel), QString("friction"));
    const Vec3 fExt = t.externalForce(p.loaded.object->mass());
    int checked = 0;
    for (const CandidateResult& c : r.candidates) {
        if (!c.valid())
            continue;
        for (const ViaPointResult& v : c.via) {
            Vec3 total = fExt;
            for (std::size_t i = 0; i < v.fingers.size(); ++i) {
                const Vec3 n_H = v.X_HO.linear() * c.contacts[i].n_O;
                const Vec3& f = v.fingers[i].force_H;
                total += f;
                // Inside the (linearised, so inscribed) friction cone around the inward normal.
                const double along = f.dot(n_H);
                QVERIFY(along >= -1e-9);
                QVERIFY((f - along * n_H).norm() <= t.mu * along + 1e-7);
            }
            QVERIFY(total.norm() < 1e-7);
        }
        ++checked;
    }
    QVERIFY(checked > 0);
}

void TestPlanner::automaticRegionFollowsTheWorkspace()
{
    Task t = reducedTask("paper_problem3_2d.json");
    t.region.automatic = true;
    t.region.step = Vec3(0.5, 0.5, 0.0);
    const Planned p = prepare(t);
    const PlanResult r = run(p, PlanOptions{});
    QVERIFY(r.poses.size() > 4);
    Eigen::AlignedBox3d workspace;
    for (const FingerMap& m : p.maps->fingers())
        workspace.extend(m.bounds());
    const double grow = p.loaded.object->maxRadius();
    for (const StartPoseResult& pose : r.poses) {
        // Shifted against the motion (down 0.5, then right 0.5): every via point stays in the grown box.
        for (const Motion& m : t.waypoints) {
            const Vec3 at = pose.position + m.dp;
            QVERIFY(at.x() >= workspace.min().x() - grow - 1e-9 && at.x() <= workspace.max().x() + grow + 1e-9);
            QVERIFY(at.y() >= workspace.min().y() - grow - 1e-9 && at.y() <= workspace.max().y() + grow + 1e-9);
        }
        QCOMPARE(pose.position.z(), 0.0);
    }
    // What the refusals count before sampling is what sampling gives.
    QCOMPARE(startPoseCount(p.loaded, startRegionBox(p.loaded, mapWorkspace(*p.maps))), static_cast<double>(r.poses.size()));
}

void TestPlanner::cancelGivesPartialResult()
{
    const Planned p = prepare(reducedTask("paper_problem3_2d.json"));
    StopCondition stop;
    stop.cancel();
    auto r = plan(p.loaded, *p.maps, PlanOptions{}, stop, {});
    QVERIFY(r.has_value());
    QVERIFY(r->partial);
    for (const StartPoseResult& pose : r->poses)
        QVERIFY(!pose.evaluated || pose.set != PoseSet::XFinal || pose.bestCandidate >= 0);
}

void TestPlanner::estimateRefusesHugeSearches()
{
    Task t = reducedTask("paper_problem3_2d.json");
    t.region.step = Vec3(1e-4, 1e-4, 0.0);
    auto loaded = loadTask(t);
    QVERIFY(loaded.has_value());
    PlanOptions o;
    o.memoryLimitBytes = std::size_t(64) << 20;
    const PlanEstimate e = estimatePlan(*loaded, o);
    QVERIFY(e.startPoses > 100'000'000 / 100);
    auto maps = prepareMaps(*loaded, o, StopCondition{}, {});
    QVERIFY(maps.has_value());
    auto r = plan(*loaded, **maps, o, StopCondition{}, {});
    QVERIFY(!r.has_value());
    QVERIFY(QString::fromStdString(r.error().message).contains("reduce the start region"));
}

void TestPlanner::automaticRegionCountedBeforeTheMaps()
{
    // The estimate before the maps counts an automatic region over the fingers' coarse reach: not
    // 1, and no more than the poses the maps' workspace then gives (the coarse reach lies inside it).
    Task t = reducedTask("paper_problem3_2d.json");
    t.region.automatic = true;
    t.region.step = Vec3(0.1, 0.1, 0.0);
    auto loaded = loadTask(t);
    QVERIFY(loaded.has_value());
    const long long before = automaticStartPoses(*loaded);
    QVERIFY2(before > 1, std::to_string(before).c_str());
    QCOMPARE(estimatePlan(*loaded, PlanOptions{}, before).startPoses, before);
    auto maps = prepareMaps(*loaded, PlanOptions{}, StopCondition{}, {});
    QVERIFY(maps.has_value());
    auto r = plan(*loaded, **maps, PlanOptions{}, StopCondition{}, {});
    QVERIFY(r.has_value());
    QVERIFY2(before <= r->totalStartPoses && 4 * before >= r->totalStartPoses,
             (std::to_string(before) + " before the maps, " + std::to_string(r->totalStartPoses) + " after").c_str());
    Task boxed = t;
    boxed.region.automatic = false;
    auto given = loadTask(boxed);
    QVERIFY(given.has_value());
    QCOMPARE(automaticStartPoses(*given), -1LL);
}

void TestPlanner::refusedBeforeTheMaps_data()
{
    QTest::addColumn<double>("mapResolution");
    QTest::addColumn<double>("step");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("start"); // of the message
    QTest::newRow("1 µm voxels") << 1e-6 << 0.5 << "planner.map_resolution" << "a map resolution of 1e-06 m gives";
    QTest::newRow("automatic region, 10 µm steps") << 0.002 << 1e-5 << "problem.region"
                                                   << "the automatic region gives a search of about";
}

void TestPlanner::refusedBeforeTheMaps()
{
    // Either would exhaust the memory once the maps or the poses were made: refused from the
    // fingertips' reach alone, naming the task file and the field.
    QFETCH(double, mapResolution);
    QFETCH(double, step);
    QFETCH(QString, place);
    QFETCH(QString, start);
    Task t = reducedTask("paper_problem3_2d.json");
    t.region.automatic = true;
    t.region.step = Vec3(step, step, 0.0);
    t.mapResolution = mapResolution;
    auto loaded = loadTask(t, "/tasks/huge.json");
    QVERIFY(loaded.has_value());
    QCOMPARE(QString::fromStdString(loaded->file.string()), QString("/tasks/huge.json"));
    const auto fits = checkSearchFits(*loaded, PlanOptions{});
    QVERIFY(!fits.has_value());
    QCOMPARE(QString::fromStdString(fits.error().file), QString("/tasks/huge.json"));
    QCOMPARE(QString::fromStdString(fits.error().place), place);
    QVERIFY2(QString::fromStdString(fits.error().message).startsWith(start), fits.error().message.c_str());
    if (place == "planner.map_resolution") {
        // prepareMaps refuses it too, for callers that do not ask first.
        auto maps = prepareMaps(*loaded, PlanOptions{}, StopCondition{}, {});
        QVERIFY(!maps.has_value());
        QCOMPARE(maps.error().toString(), fits.error().toString());
    }
}

void TestPlanner::suggestedMapResolutionFits()
{
    // The resolution the refusal suggests passes under the same limit; half of it does not.
    Task t = reducedTask("paper_problem3_2d.json");
    t.mapResolution = 1e-5;
    auto loaded = loadTask(t);
    QVERIFY(loaded.has_value());
    PlanOptions o;
    o.memoryLimitBytes = std::size_t(64) << 20;
    const auto refused = checkSearchFits(*loaded, o);
    QVERIFY(!refused.has_value());
    const std::string& message = refused.error().message;
    const std::string key = "(at least ";
    const std::size_t at = message.find(key);
    QVERIFY2(at != std::string::npos, message.c_str());
    const double suggested = std::stod(message.substr(at + key.size()));
    QVERIFY2(suggested > t.mapResolution, message.c_str());
    Task fine = t;
    fine.mapResolution = suggested;
    auto fits = loadTask(fine);
    QVERIFY(fits.has_value());
    const auto passed = checkSearchFits(*fits, o);
    QVERIFY2(passed.has_value(), passed ? "" : passed.error().toString().c_str());
    Task finer = t;
    finer.mapResolution = suggested / 2;
    auto tooFine = loadTask(finer);
    QVERIFY(tooFine.has_value());
    QVERIFY(!checkSearchFits(*tooFine, o).has_value());
}

void TestPlanner::loadTaskNamesTheFields_data()
{
    // A task edited in memory (as in the GUI) meets the checks the reader cannot make without the
    // hand, and those it makes while reading a file: each names its field as the task file does.
    QTest::addColumn<QString>("change");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    QTest::newRow("a finger the hand lacks")
        << "unknown finger" << "hand.fingers[1]"
        << "expected one of the fingers of planar2d.profile.json (\"left\", \"right\"), found \"pinky\"";
    QTest::newRow("a finger twice") << "finger twice" << "hand.fingers[1]" << "finger \"left\" is listed twice";
    QTest::newRow("a contact of an unused finger")
        << "unused contact" << "problem.grasps[0].contacts[1].finger"
        << "expected one of the used fingers (hand.fingers: \"left\", \"right\"), found \"middle\"";
    QTest::newRow("two contacts of a finger") << "contact twice" << "problem.grasps[0].contacts[1].finger"
                                              << "finger \"left\" has two contacts in this grasp";
    QTest::newRow("a contact missing") << "contact missing" << "problem.grasps[2].contacts"
                                       << "expected one contact for each of the 2 used fingers, found 1";
    QTest::newRow("no grasps") << "no grasps" << "problem.grasps" << "problem 1 needs candidate grasps";
    QTest::newRow("no start poses") << "no start poses" << "problem.start_poses" << "problem 1 needs at least one start pose";
}

void TestPlanner::loadTaskNamesTheFields()
{
    QFETCH(QString, change);
    QFETCH(QString, place);
    QFETCH(QString, message);
    auto read = readTask(kTasks / "paper_problem1_2d.json");
    QVERIFY(read.has_value());
    Task t = *read;
    if (change == "unknown finger")
        t.fingers[1] = "pinky";
    else if (change == "finger twice")
        t.fingers[1] = "left";
    else if (change == "unused contact")
        t.grasps[0].contacts[1].finger = "middle";
    else if (change == "contact twice")
        t.grasps[0].contacts[1].finger = "left";
    else if (change == "contact missing")
        t.grasps[2].contacts.pop_back();
    else if (change == "no grasps")
        t.grasps.clear();
    else
        t.startPoses.clear();
    auto loaded = loadTask(t, "/tasks/edited.json");
    QVERIFY(!loaded.has_value());
    QCOMPARE(QString::fromStdString(loaded.error().file), QString("/tasks/edited.json"));
    QCOMPARE(QString::fromStdString(loaded.error().place), place);
    QCOMPARE(QString::fromStdString(loaded.error().message), message);
}

QTEST_APPLESS_MAIN(TestPlanner)
#include "tst_planner.moc"
