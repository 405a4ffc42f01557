// The bad-input corpus in tests/data/tasks: one defect per file, and the exact error it must give.
#include "core/model/object_model.h"
#include "core/model/task.h"

#include <QTest>

#include <filesystem>

using namespace dexplan;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(DEXPLAN_TEST_DATA_DIR).lexically_normal();

} // namespace

class TestTaskErrors : public QObject {
    Q_OBJECT
private slots:
    void readErrors_data();
    void readErrors();
    void objectErrors_data();
    void objectErrors();
    void validFilesPass_data();
    void validFilesPass();
};

void TestTaskErrors::readErrors_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    auto row = [](const char* file, const char* place, const char* message) {
        QTest::newRow(file) << file << place << QString::fromUtf8(message);
    };
    // Syntax: the line and column, as the JSON parser saw them.
    row("truncated.json", "line 13, column 1", "JSON syntax error in object: unexpected end of input; expected '}'");
    row("malformed.json", "line 5, column 8",
        "JSON syntax error in object: unexpected string literal; expected '}' (is a comma missing before it?)");
    row("nan_literal.json", "line 9, column 57",
        "JSON syntax error in value: invalid literal; last read: '\"mass\": N' (JSON has no NaN or Infinity: numbers must be finite)");
    row("infinity_literal.json", "line 9, column 43",
        "JSON syntax error in value: invalid literal; last read: '\"radius\": I' (JSON has no NaN or Infinity: numbers must be finite)");
    row("huge_exponent.json", "object.radius", "expected a finite number, found 1e999 (out of range, at line 9, column 47)");
    row("duplicate_key.json", "motion.via_points", "duplicate field (a field may appear once in an object)");
    row("empty.json", "", "task file is empty; expected a JSON object");
    row("top_level_array.json", "", "expected a JSON object at the top level, found an array of 3 values");
    // Identity of the format.
    row("wrong_format.json", "format", "expected \"dexplan-task\", found \"dexplan-plan\"");
    row("newer_version.json", "version", "this file is version 2; this reader reads version 1");
    // Types.
    row("wrong_type.json", "motion.via_points", "expected an integer, found the string \"five\"");
    row("not_integer.json", "motion.via_points", "expected an integer, found 5.5");
    row("nan_string.json", "object.mass", "expected a number, found the string \"NaN\"");
    row("bool_for_number.json", "contact.mu", "expected a number, found true");
    row("short_vector.json", "motion.waypoints[2].dp", "expected an array of 3 numbers, found an array of 2 values");
    // Ranges and counts.
    row("negative_step.json", "problem.region.step[1]", "expected a number > 0 m, found -0.005");
    row("zero_via_points.json", "motion.via_points", "expected an integer from 2 to 100000, found 0");
    row("problem_4.json", "problem.type", "expected an integer from 1 to 3, found 4");
    row("min_above_max.json", "problem.region.max[0]", "expected max >= min (0.03), found 0.02");
    row("huge_grid.json", "problem.region",
        "the region has 8e+12 start poses (20001 × 20001 × 20001 positions × 1 orientations), more than the limit of "
        "10000000; use larger steps or a smaller box");
    row("rpy_out_of_range.json", "motion.waypoints[0].drpy_deg[1]", "expected pitch in [-90, 90] degrees, found 120");
    row("normal_not_unit.json", "problem.grasps[0].contacts[0].normal",
        "expected a unit vector (length 1 within 0.001), found length 0.5");
    // Fields.
    row("unknown_field.json", "object.colour",
        "unknown field; expected one of: shape, radius, mass, density, center_of_mass, spacing, max_points");
    row("missing_field.json", "object.radius", "required field is missing");
    row("missing_section.json", "object", "required field is missing");
    row("unknown_force_model.json", "contact.force_model", "expected \"min-norm\" or \"friction\", found \"max-norm\"");
    row("unknown_shape.json", "object.shape",
        "expected \"mesh\", \"box\", \"rectangle\", \"sphere\" or \"cylinder\", found \"torus\"");
    row("region_in_wrong_problem.json", "problem.region",
        "not used by problem 1 (it takes start_poses; a region belongs to problems 2 and 3)");
    // Consistency.
    row("unknown_finger.json", "problem.grasps[0].contacts[2].finger",
        "expected one of the used fingers (hand.fingers: \"thumb\", \"index\", \"middle\"), found \"ring\"");
    row("finger_twice.json", "problem.grasps[0].contacts[2].finger", "finger \"index\" has two contacts in this grasp");
    row("too_few_contacts.json", "problem.grasps[0].contacts", "expected one contact for each of the 3 used fingers, found 2");
    row("two_fingers_in_space.json", "hand.fingers", "expected at least 3 fingers for force closure in space, found 2");
    row("planar_out_of_plane.json", "object.shape", "a planar task (hand.planar) needs a \"rectangle\" object, found \"sphere\"");
    row("backslash_path.json", "hand.profile",
        "expected '/' as the path separator, found '\\' in \"..\\\\hands\\\\dlr_hit2.profile.json\"");
}

void TestTaskErrors::readErrors()
{
    QFETCH(QString, file);
    QFETCH(QString, place);
    QFETCH(QString, message);
    const fs::path path = kData / "tasks" / file.toStdString();
    QVERIFY2(fs::exists(path), path.c_str());
    const Expected<Task> task = readTask(path);
    QVERIFY2(!task, "the file was accepted");
    QCOMPARE(QString::fromStdString(task.error().file), QString::fromStdString(path.string()));
    QCOMPARE(QString::fromStdString(task.error().place), place);
    QCOMPARE(QString::fromStdString(task.error().message), message);
}

void TestTaskErrors::objectErrors_data()
{
    // Files that read fine but name a mesh the object cannot be made from.
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<QString>("place");
    QTest::addColumn<QString>("message");
    const QString objects = QString::fromStdString((kData / "objects").string());
    QTest::newRow("missing mesh") << "missing_mesh.json" << "does_not_exist.stl" << "" << "mesh file not found";
    QTest::newRow("empty mesh") << "empty_mesh.json" << "empty.stl" << "" << "mesh file is empty";
    QTest::newRow("not a mesh") << "not_a_mesh.json" << "not_a_mesh.stl" << ""
                                << "not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage "
                                   "representation for " + objects + "/not_a_mesh.stl.";
    QTest::newRow("points only") << "points_only_mesh.json" << "points_only.obj" << ""
                                 << "mesh has no triangles";
    QTest::newRow("open mesh") << "open_mesh_without_mass.json" << "open_box.obj" << "object.mass"
                               << "the mesh is not closed (4 boundary or non-manifold edges), so its volume is unreliable: give the mass";
    QTest::newRow("non-manifold mesh") << "non_manifold_mesh_without_mass.json" << "fin_cube.obj" << "object.mass"
                                       << "the mesh is not closed (3 boundary or non-manifold edges), so its volume is unreliable: give the mass";
}

void TestTaskErrors::objectErrors()
{
    QFETCH(QString, file);
    QFETCH(QString, mesh);
    QFETCH(QString, place);
    QFETCH(QString, message);
    const Expected<Task> task = readTask(kData / "tasks" / file.toStdString());
    QVERIFY2(task, task ? "" : task.error().toString().c_str());
    const fs::path meshPath = kData / "objects" / mesh.toStdString();
    QCOMPARE(task->object.mesh, meshPath);
    const Expected<ObjectModel> object = ObjectModel::create(task->object);
    QVERIFY2(!object, "the object was made");
    QCOMPARE(QString::fromStdString(object.error().file), QString::fromStdString(meshPath.string()));
    QCOMPARE(QString::fromStdString(object.error().place), place);
    QCOMPARE(QString::fromStdString(object.error().message), message);
}

void TestTaskErrors::validFilesPass_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("minimal") << "valid_minimal.json";
    QTest::newRow("closed mesh with mixed winding") << "closed_mesh.json";
}

void TestTaskErrors::validFilesPass()
{
    // The corpus's base files are valid: each bad file differs from them by its one defect.
    QFETCH(QString, file);
    const Expected<Task> task = readTask(kData / "tasks" / file.toStdString());
    QVERIFY2(task, task ? "" : task.error().toString().c_str());
    const Expected<ObjectModel> object = ObjectModel::create(task->object);
    QVERIFY2(object, object ? "" : object.error().toString().c_str());
}

QTEST_APPLESS_MAIN(TestTaskErrors)
#include "tst_task_errors.moc"
