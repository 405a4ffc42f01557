// Hostile and broken inputs through dexplan-cli, as a user meets them: every case must end with
// exit code 2 and one line on stderr that names the file, the place and what was wrong, exactly
// as pinned here. The corpus is tests/data/{tasks,hands,objects} (shared with the readers' own
// tests) and tests/data/reliability; meshes too large to check in are made in a temporary folder.

#include "tests/reliability/cli_runner.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringDecoder>
#include <QTemporaryDir>
#include <QTest>

#include <map>
#include <set>
#include <string>

using reliability::CliRun;
using reliability::runCli;

namespace {

const QString kData = QDir::cleanPath(QStringLiteral(DEXPLAN_TEST_DATA_DIR));

struct Case {
    const char* file;    ///< relative to tests/data
    const char* message; ///< stderr after "dexplan-cli: ", with {data} for tests/data
};

// Task files, through `dexplan-cli info TASK`.
const Case kTaskCases[] = {
    {"tasks/backslash_path.json",
     "{data}/tasks/backslash_path.json: hand.profile: expected '/' as the path separator, found '\\' in \"..\\\\hands\\\\dlr_hit2.profile.json\""},
    {"tasks/bool_for_number.json",
     "{data}/tasks/bool_for_number.json: contact.mu: expected a number, found true"},
    {"tasks/duplicate_key.json",
     "{data}/tasks/duplicate_key.json: motion.via_points: duplicate field (a field may appear once in an object)"},
    {"tasks/empty.json",
     "{data}/tasks/empty.json: task file is empty; expected a JSON object"},
    {"tasks/empty_mesh.json",
     "{data}/objects/empty.stl: mesh file is empty"},
    {"tasks/finger_twice.json",
     "{data}/tasks/finger_twice.json: problem.grasps[0].contacts[2].finger: finger \"index\" has two contacts in this grasp"},
    {"tasks/huge_exponent.json",
     "{data}/tasks/huge_exponent.json: object.radius: expected a finite number, found 1e999 (out of range, at line 9, column 47)"},
    {"tasks/huge_grid.json",
     "{data}/tasks/huge_grid.json: problem.region: the region has 8e+12 start poses (20001 × 20001 × 20001 positions × 1 orientations), more than the limit of 10000000; use larger steps or a smaller box"},
    {"tasks/infinity_literal.json",
     "{data}/tasks/infinity_literal.json: line 9, column 43: JSON syntax error in value: invalid literal; last read: '\"radius\": I' (JSON has no NaN or Infinity: numbers must be finite)"},
    {"tasks/malformed.json",
     "{data}/tasks/malformed.json: line 5, column 8: JSON syntax error in object: unexpected string literal; expected '}' (is a comma missing before it?)"},
    {"tasks/min_above_max.json",
     "{data}/tasks/min_above_max.json: problem.region.max[0]: expected max >= min (0.03), found 0.02"},
    {"tasks/missing_field.json",
     "{data}/tasks/missing_field.json: object.radius: required field is missing"},
    {"tasks/missing_mesh.json",
     "{data}/objects/does_not_exist.stl: mesh file not found"},
    {"tasks/missing_section.json",
     "{data}/tasks/missing_section.json: object: required field is missing"},
    {"tasks/nan_literal.json",
     "{data}/tasks/nan_literal.json: line 9, column 57: JSON syntax error in value: invalid literal; last read: '\"mass\": N' (JSON has no NaN or Infinity: numbers must be finite)"},
    {"tasks/nan_string.json",
     "{data}/tasks/nan_string.json: object.mass: expected a number, found the string \"NaN\""},
    {"tasks/negative_step.json",
     "{data}/tasks/negative_step.json: problem.region.step[1]: expected a number > 0 m, found -0.005"},
    {"tasks/newer_version.json",
     "{data}/tasks/newer_version.json: version: this file is version 2; this reader reads version 1"},
    {"tasks/non_manifold_mesh_without_mass.json",
     "{data}/objects/fin_cube.obj: object.mass: the mesh is not closed (3 boundary or non-manifold edges), so its volume is unreliable: give the mass"},
    {"tasks/normal_not_unit.json",
     "{data}/tasks/normal_not_unit.json: problem.grasps[0].contacts[0].normal: expected a unit vector (length 1 within 0.001), found length 0.5"},
    {"tasks/not_a_mesh.json",
     "{data}/objects/not_a_mesh.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage representation for {data}/objects/not_a_mesh.stl."},
    {"tasks/not_integer.json",
     "{data}/tasks/not_integer.json: motion.via_points: expected an integer, found 5.5"},
    {"tasks/open_mesh_without_mass.json",
     "{data}/objects/open_box.obj: object.mass: the mesh is not closed (4 boundary or non-manifold edges), so its volume is unreliable: give the mass"},
    {"tasks/planar_out_of_plane.json",
     "{data}/tasks/planar_out_of_plane.json: object.shape: a planar task (hand.planar) needs a \"rectangle\" object, found \"sphere\""},
    {"tasks/points_only_mesh.json",
     "{data}/objects/points_only.obj: mesh has no triangles"},
    {"tasks/problem_4.json",
     "{data}/tasks/problem_4.json: problem.type: expected an integer from 1 to 3, found 4"},
    {"tasks/region_in_wrong_problem.json",
     "{data}/tasks/region_in_wrong_problem.json: problem.region: not used by problem 1 (it takes start_poses; a region belongs to problems 2 and 3)"},
    {"tasks/rpy_out_of_range.json",
     "{data}/tasks/rpy_out_of_range.json: motion.waypoints[0].drpy_deg[1]: expected pitch in [-90, 90] degrees, found 120"},
    {"tasks/short_vector.json",
     "{data}/tasks/short_vector.json: motion.waypoints[2].dp: expected an array of 3 numbers, found an array of 2 values"},
    {"tasks/too_few_contacts.json",
     "{data}/tasks/too_few_contacts.json: problem.grasps[0].contacts: expected one contact for each of the 3 used fingers, found 2"},
    {"tasks/top_level_array.json",
     "{data}/tasks/top_level_array.json: expected a JSON object at the top level, found an array of 3 values"},
    {"tasks/truncated.json",
     "{data}/tasks/truncated.json: line 13, column 1: JSON syntax error in object: unexpected end of input; expected '}'"},
    {"tasks/two_fingers_in_space.json",
     "{data}/tasks/two_fingers_in_space.json: hand.fingers: expected at least 3 fingers for force closure in space, found 2"},
    {"tasks/unknown_field.json",
     "{data}/tasks/unknown_field.json: object.colour: unknown field; expected one of: shape, radius, mass, density, center_of_mass, spacing, max_points"},
    {"tasks/unknown_finger.json",
     "{data}/tasks/unknown_finger.json: problem.grasps[0].contacts[2].finger: expected one of the used fingers (hand.fingers: \"thumb\", \"index\", \"middle\"), found \"ring\""},
    {"tasks/unknown_force_model.json",
     "{data}/tasks/unknown_force_model.json: contact.force_model: expected \"min-norm\" or \"friction\", found \"max-norm\""},
    {"tasks/unknown_shape.json",
     "{data}/tasks/unknown_shape.json: object.shape: expected \"mesh\", \"box\", \"rectangle\", \"sphere\" or \"cylinder\", found \"torus\""},
    {"tasks/wrong_format.json",
     "{data}/tasks/wrong_format.json: format: expected \"dexplan-task\", found \"dexplan-plan\""},
    {"tasks/wrong_type.json",
     "{data}/tasks/wrong_type.json: motion.via_points: expected an integer, found the string \"five\""},
    {"tasks/zero_via_points.json",
     "{data}/tasks/zero_via_points.json: motion.via_points: expected an integer from 2 to 100000, found 0"},
    {"reliability/tasks/cone_edges_huge.json",
     "{data}/reliability/tasks/cone_edges_huge.json: contact.cone_edges: expected an integer from 3 to 64, found 100000"},
    {"reliability/tasks/deep_nesting.json",
     "{data}/reliability/tasks/deep_nesting.json: name: values nested more than 64 levels deep; a task file needs 7 at most"},
    {"reliability/tasks/finger_not_in_hand.json",
     "{data}/reliability/tasks/finger_not_in_hand.json: hand.fingers[2]: expected one of the fingers of dlr_hit2.profile.json (\"thumb\", \"index\", \"middle\", \"ring\", \"little\"), found \"pinky\""},
    {"reliability/tasks/grasp_stride_zero.json",
     "{data}/reliability/tasks/grasp_stride_zero.json: problem.grasp_stride: expected an integer from 1 to 1000000, found 0"},
    {"reliability/tasks/invalid_utf8.json",
     "{data}/reliability/tasks/invalid_utf8.json: line 4, column 15: JSON syntax error in value: invalid string: ill-formed UTF-8 byte; last read: '\"min<0xFF>'"},
    {"reliability/tasks/latin1_mesh_name.json",
     "{data}/reliability/tasks/latin1_mesh_name.json: line 9, column 52: JSON syntax error in value: invalid string: ill-formed UTF-8 byte; last read: '\"../objects/W<0xFC>'"},
    {"reliability/tasks/map_resolution_zero.json",
     "{data}/reliability/tasks/map_resolution_zero.json: planner.map_resolution: expected a number > 0 m, found 0"},
    {"reliability/tasks/mass_negative.json",
     "{data}/reliability/tasks/mass_negative.json: object.mass: expected a number > 0 kg, found -0.08"},
    {"reliability/tasks/max_points_huge.json",
     "{data}/reliability/tasks/max_points_huge.json: object.max_points: expected an integer from 1 to 10000000, found 1000000000000"},
    {"reliability/tasks/max_points_negative.json",
     "{data}/reliability/tasks/max_points_negative.json: object.max_points: expected an integer from 1 to 10000000, found -1"},
    {"reliability/tasks/mesh_ascii_stl_truncated.json",
     "{data}/reliability/objects/truncated_ascii.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): STL: Invalid number of vertices"},
    {"reliability/tasks/mesh_dae_index_not_whole.json",
     "{data}/reliability/objects/index_decimal_point.dae: not a readable COLLADA file: line 18, column 37: the index list <p> holds '.', where only whole numbers belong"},
    {"reliability/tasks/mesh_degenerate.json",
     "{data}/reliability/objects/degenerate.obj: mesh has no triangles of non-zero area"},
    {"reliability/tasks/mesh_huge_coordinates.json",
     "{data}/reliability/objects/huge_coordinates.obj: mesh has a vertex that is not a finite number"},
    {"reliability/tasks/mesh_index_out_of_range.json",
     "{data}/reliability/objects/index_out_of_range.obj: not a readable mesh (STL, OBJ, DAE or PLY expected): OBJ: vertex index out of range"},
    {"reliability/tasks/mesh_is_a_folder.json",
     "{data}/reliability/objects: expected a mesh file, found a folder or a device"},
    {"reliability/tasks/mesh_json_named_obj.json",
     "{data}/reliability/objects/task.obj: mesh has no triangles"},
    {"reliability/tasks/mesh_nan_vertex.json",
     "{data}/reliability/objects/nan_vertex.obj: mesh has a vertex that is not a finite number"},
    {"reliability/tasks/mesh_outside_folder.json",
     "/nonexistent/outside.stl: mesh file not found"},
    {"reliability/tasks/mesh_ply_element_without_name.json",
     "{data}/reliability/objects/element_without_name.ply: not a readable PLY file: line 7: expected 'element NAME COUNT', found 'element '"},
    {"reliability/tasks/mesh_ply_faces_without_indices.json",
     "{data}/reliability/objects/faces_without_indices.ply: mesh has no triangles of non-zero area"},
    {"reliability/tasks/mesh_ply_index_out_of_range.json",
     "{data}/reliability/objects/index_out_of_range.ply: not a readable mesh: face 2 refers to vertex 99, but there are 4 vertices"},
    {"reliability/tasks/mesh_png_named_stl.json",
     "{data}/reliability/objects/picture.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage representation for {data}/reliability/objects/picture.stl."},
    {"reliability/tasks/mesh_stl_too_short.json",
     "{data}/reliability/objects/too_short.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage representation for {data}/reliability/objects/too_short.stl."},
    {"reliability/tasks/mu_negative.json",
     "{data}/reliability/tasks/mu_negative.json: contact.mu: expected a number >= 0, found -0.5"},
    {"reliability/tasks/nul_byte.json",
     "{data}/reliability/tasks/nul_byte.json: line 3, column 11: JSON syntax error in object key: invalid string: control character U+0000 (NUL) must be escaped to \\u0000; last read: '\"version<U+0000>'; expected string literal"},
    {"reliability/tasks/orientation_step_negative.json",
     "{data}/reliability/tasks/orientation_step_negative.json: problem.region.rpy_step_deg[2]: expected a number >= 0 degrees, found -10"},
    {"reliability/tasks/planar_task_spatial_hand.json",
     "{data}/reliability/tasks/planar_task_spatial_hand.json: hand.planar: the task says the hand is planar, but its profile dlr_hit2.profile.json says spatial"},
    {"reliability/tasks/profile_is_a_urdf.json",
     "{data}/hands/ok.urdf: line 1, column 1: not valid JSON: syntax error while parsing value - invalid literal; last read: '<'"},
    {"reliability/tasks/profile_missing.json",
     "{data}/reliability/hands/does_not_exist.profile.json: hand profile not found"},
    {"reliability/tasks/profile_outside_folder.json",
     "/nonexistent/hand.profile.json: hand profile not found"},
    {"reliability/tasks/profile_png.json",
     "{data}/reliability/objects/picture.png: line 1, column 1: not valid JSON: syntax error while parsing value - invalid literal; last read: '<0x89>'"},
    {"reliability/tasks/radius_zero.json",
     "{data}/reliability/tasks/radius_zero.json: object.radius: expected a number > 0 m, found 0"},
    {"reliability/tasks/spacing_zero.json",
     "{data}/reliability/tasks/spacing_zero.json: object.spacing: expected a number > 0 m, found 0"},
    {"reliability/tasks/top_k_negative.json",
     "{data}/reliability/tasks/top_k_negative.json: planner.top_k: expected an integer from 1 to 1000000, found -5"},
    {"reliability/tasks/via_points_beyond_int64.json",
     "{data}/reliability/tasks/via_points_beyond_int64.json: motion.via_points: expected an integer, found 1e+23"},
    {"reliability/tasks/via_points_huge.json",
     "{data}/reliability/tasks/via_points_huge.json: motion.via_points: expected an integer from 2 to 100000, found 1000000"},
};

const Case kHandCases[] = {
    {"hands/bad_angle.profile.json",
     "{data}/hands/bad_angle.profile.json: fingers[0].contact_angle_deg: expected an angle in [0, 180] degrees, found 270"},
    {"hands/base_joint_on_finger.profile.json",
     "{data}/hands/base_joint_on_finger.profile.json: base_joint_values.j1: joint 'j1' lies on the chain of finger 'f'; only joints off the fingers take reference values"},
    {"hands/duplicate_field.profile.json",
     "{data}/hands/duplicate_field.profile.json: line 6: duplicate field 'planar' (each field may appear once)"},
    {"hands/loop.profile.json",
     "{data}/hands/loop.urdf: joint 'j3' (line 25): link 'proximal' is already the child of joint 'j1': a URDF must be a tree (this closes a loop or gives the link a second parent)"},
    {"hands/lower_above_upper.profile.json",
     "{data}/hands/lower_above_upper.urdf: joint 'j2' (line 18): lower limit 1.2 is above upper limit 0.2 (expected lower <= upper)"},
    {"hands/malformed.profile.json",
     "{data}/hands/malformed.urdf: line 7, column 5: malformed XML: Error reading Attributes."},
    {"hands/missing_field.profile.json",
     "{data}/hands/missing_field.profile.json: fingers[0].pad_normal: missing field (required)"},
    {"hands/missing_link.profile.json",
     "{data}/hands/missing_link.urdf: joint 'j2' (line 15): child link 'tip' is not defined (no <link name=\"tip\"> in the URDF)"},
    {"hands/missing_mesh.profile.json",
     "{data}/hands/missing_mesh.urdf: link 'tip' (line 9): mesh 'meshes/not_there.stl' not found (looked for {data}/hands/meshes/not_there.stl)"},
    {"hands/missing_urdf.profile.json",
     "{data}/hands/missing_urdf.profile.json: urdf: URDF file '{data}/hands/not_there.urdf' not found"},
    {"hands/nan.profile.json",
     "{data}/hands/nan.profile.json: line 9, column 80: not valid JSON: syntax error while parsing value - invalid literal; last read: '\"tip_radius\": N'"},
    {"hands/negative_effort.profile.json",
     "{data}/hands/negative_effort.urdf: joint 'j2' (line 18): effort limit must be > 0 (N·m or N), found -2"},
    {"hands/newer_version.profile.json",
     "{data}/hands/newer_version.profile.json: version: expected version 1, found 2 (a newer format)"},
    {"hands/overflow.profile.json",
     "{data}/hands/overflow.profile.json: line 9: not a usable JSON value: number overflow parsing '1e999' (expected a finite number)"},
    {"hands/unknown_base_joint.profile.json",
     "{data}/hands/unknown_base_joint.profile.json: base_joint_values.wrist: joint 'wrist' is not in the URDF '{data}/hands/ok.urdf'"},
    {"hands/unknown_field.profile.json",
     "{data}/hands/unknown_field.profile.json: fingers[0].tip_radious: unknown field (known fields: contact_angle_deg, name, pad_normal, tip_center, tip_link, tip_radius)"},
    {"hands/unknown_mimic.profile.json",
     "{data}/hands/unknown_mimic.urdf: joint 'j2' (line 18): mimics joint 'j9', which is not in the URDF"},
    {"hands/unknown_palm_link.profile.json",
     "{data}/hands/unknown_palm_link.profile.json: palm_links[0]: link 'hand' is not in the URDF '{data}/hands/ok.urdf'"},
    {"hands/unknown_tip_link.profile.json",
     "{data}/hands/unknown_tip_link.profile.json: fingers[0].tip_link: link 'fingertip' is not in the URDF '{data}/hands/ok.urdf'"},
    {"hands/unknown_top_field.profile.json",
     "{data}/hands/unknown_top_field.profile.json: fingertips: unknown field (known fields: base_joint_values, description, fingers, format, name, package_paths, palm_links, planar, urdf, version)"},
    {"hands/wrong_format.profile.json",
     "{data}/hands/wrong_format.profile.json: format: expected 'dexplan-hand-profile', found 'dexplan-task'"},
    {"hands/wrong_type.profile.json",
     "{data}/hands/wrong_type.profile.json: fingers[0].tip_radius: expected a number, found a string ('0.01')"},
    {"hands/wrong_vector.profile.json",
     "{data}/hands/wrong_vector.profile.json: fingers[0].tip_center: expected an array of 3 numbers [x, y, z], found an array of 2"},
    {"hands/zero_effort.profile.json",
     "{data}/hands/zero_effort.urdf: joint 'j1' (line 12): effort limit must be > 0 (N·m or N), found 0"},
    {"hands/zero_pad_normal.profile.json",
     "{data}/hands/zero_pad_normal.profile.json: fingers[0].pad_normal: expected a non-zero direction, found [0, 0, 0]"},
    {"reliability/hands/profile_same_tip_twice.profile.json",
     "{data}/reliability/hands/profile_same_tip_twice.profile.json: fingers[1].tip_link: joint 'j1' lies on the chains of fingers 'f' and 'g'; a joint drives one finger only (make the link below it a palm link)"},
    {"reliability/hands/profile_tip_in_palm.profile.json",
     "{data}/reliability/hands/profile_tip_in_palm.profile.json: fingers[0].tip_link: link 'tip' is a palm link, not a fingertip"},
    {"reliability/hands/profile_tip_is_palm.profile.json",
     "{data}/reliability/hands/profile_tip_is_palm.profile.json: fingers[0].tip_link: link 'palm' is a palm link, not a fingertip"},
    {"reliability/hands/urdf_empty.profile.json",
     "{data}/reliability/hands/urdf_empty.urdf: the URDF file is empty; expected XML with a <robot> element"},
    {"reliability/hands/urdf_inf_effort.profile.json",
     "{data}/reliability/hands/urdf_inf_effort.urdf: invalid URDF: effort value (inf) is not a valid float; Could not parse limit element for joint [j2]; joint xml is not initialized correctly"},
    {"reliability/hands/urdf_json.profile.json",
     "{data}/reliability/hands/urdf_json_named.urdf: line 1, column 1: not XML, so not a URDF: expected '<' (a URDF is XML with a <robot> element), found '{' (a JSON file?)"},
    {"reliability/hands/urdf_mesh_outside_folder.profile.json",
     "{data}/reliability/hands/urdf_mesh_outside_folder.urdf: link 'tip' (line 9): mesh '../../../../../../../../../../nonexistent/tip.stl' not found (looked for /nonexistent/tip.stl)"},
    {"reliability/hands/urdf_mesh_png.profile.json",
     "{data}/reliability/hands/urdf_mesh_png.urdf: link 'tip' (line 9): mesh '../objects/picture.stl': {data}/reliability/objects/picture.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage representation for {data}/reliability/objects/picture.stl."},
    {"reliability/hands/urdf_mesh_stl_too_short.profile.json",
     "{data}/reliability/hands/urdf_mesh_stl_too_short.urdf: link 'tip' (line 9): mesh '../objects/too_short.stl': {data}/reliability/objects/too_short.stl: not a readable mesh (STL, OBJ, DAE or PLY expected): Failed to determine STL storage representation for {data}/reliability/objects/too_short.stl."},
    {"reliability/hands/urdf_mesh_unknown_package.profile.json",
     "{data}/reliability/hands/urdf_mesh_unknown_package.urdf: link 'tip' (line 9): package 'no_such_package' of 'package://no_such_package/meshes/tip.stl' not found (searched upward from {data}/reliability/hands; add its parent folder to package_paths)"},
    {"reliability/hands/urdf_mimic_cycle.profile.json",
     "{data}/reliability/hands/urdf_mimic_cycle.urdf: joint 'j1' (line 12): mimic joints mimic each other in a circle"},
    {"reliability/hands/urdf_nan_axis.profile.json",
     "{data}/reliability/hands/urdf_nan_axis.urdf: invalid URDF: Malformed axis element for joint [j2]: Unable to parse component [nan] to a double (while parsing a vector value); joint xml is not initialized correctly"},
    {"reliability/hands/urdf_nan_limit.profile.json",
     "{data}/reliability/hands/urdf_nan_limit.urdf: invalid URDF: lower value (nan) is not a valid float; Could not parse limit element for joint [j2]; joint xml is not initialized correctly"},
    {"reliability/hands/urdf_nan_origin.profile.json",
     "{data}/reliability/hands/urdf_nan_origin.urdf: invalid URDF: Unable to parse component [nan] to a double (while parsing a vector value); Malformed parent origin element for joint [j2]; joint xml is not initialized correctly"},
    {"reliability/hands/urdf_not_a_robot.profile.json",
     "{data}/reliability/hands/urdf_not_a_robot.urdf: not a URDF: expected a <robot> element at the top level"},
    {"reliability/hands/urdf_png.profile.json",
     "{data}/reliability/objects/picture.png: line 1, column 1: not XML, so not a URDF: expected '<' (a URDF is XML with a <robot> element), found the byte 0x89 (a binary file?)"},
    {"reliability/hands/urdf_self_mimic.profile.json",
     "{data}/reliability/hands/urdf_self_mimic.urdf: joint 'j2' (line 18): mimic joints mimic each other in a circle"},
    {"reliability/hands/urdf_zero_axis.profile.json",
     "{data}/reliability/hands/urdf_zero_axis.urdf: joint 'j2' (line 18): joint axis must be a non-zero vector, found (0 0 0)"},
};

// Result files, through `dexplan-cli merge -o OUT RESULT` (their reader is parseResult).
const Case kResultCases[] = {
    {"reliability/results/empty.json", "{data}/reliability/results/empty.json: result file is empty; expected a JSON object"},
    {"reliability/results/picture.json",
     "{data}/reliability/results/picture.json: line 1, column 1: JSON syntax error in value: invalid literal; last read: '<0x89>'"},
    {"reliability/results/truncated.json",
     "{data}/reliability/results/truncated.json: line 37, column 10: JSON syntax error in object key: invalid string: missing closing quote; last read: '\"torqu'; expected string literal"},
    {"reliability/results/wrong_format.json",
     "{data}/reliability/results/wrong_format.json: format: expected \"dexplan-result\", found the string \"dexplan-task\""},
    {"reliability/results/newer_version.json",
     "{data}/reliability/results/newer_version.json: version: this file is version 2; this reader reads version 1"},
    {"reliability/results/missing_start_poses.json",
     "{data}/reliability/results/missing_start_poses.json: start_poses: required field is missing"},
    {"reliability/results/problem_not_an_integer.json",
     "{data}/reliability/results/problem_not_an_integer.json: problem: expected an integer, found the string \"one\""},
};

// Result files the fuzzers found (they live in fuzz/regressions, outside the data folder): the
// message after "dexplan-cli: FILE: ".
const std::map<std::string, const char*> kFuzzedResults = {
    {"../../fuzz/regressions/result/grid_index_not_an_array.json",
     "start_poses[0].grid_index: expected an array of 3 integers, found the string \"x\""},
    {"../../fuzz/regressions/result/number_overflow.json",
     "max_quality: expected a finite number, found 1e999 (out of range, at line 23, column 21)"},
    {"../../fuzz/regressions/result/reason_count_not_a_number.json",
     "counts.by_reason.valid: expected an integer, found the string \"many\""},
    {"../../fuzz/regressions/result/candidate_start_pose_out_of_range.json",
     "candidates[0].start_pose: expected an index below 2, found 99"},
    {"../../fuzz/regressions/result/best_candidate_out_of_range.json",
     "start_poses[0].best_candidate: expected -1 or an index below 2, found 1000000"},
};

// Files of the corpus that are valid on purpose (each bad file differs from one of them).
const std::set<QString> kValid = {"tasks/valid_minimal.json", "tasks/closed_mesh.json", "hands/ok.profile.json",
                                  "hands/pkg/tiny_pkg.profile.json",
                                  // A UTF-8 byte order mark is tolerated.
                                  "reliability/tasks/utf8_bom.json"};

/// What stderr must be, as bytes: the messages that quote bytes which are not UTF-8 (a Latin-1
/// name, a binary file) show them as <0xNN>, so that every message is valid UTF-8.
QByteArray expected(const char* message)
{
    return "dexplan-cli: " + QByteArray(message).replace("{data}", kData.toUtf8()) + "\n";
}

/// The minimal valid task (tests/data/tasks/valid_minimal.json) with some fields replaced.
QByteArray minimalTaskWith(const QString& profile, const QJsonObject& object = {})
{
    QFile f(kData + "/tasks/valid_minimal.json");
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read valid_minimal.json");
    QJsonObject task = QJsonDocument::fromJson(f.readAll()).object();
    QJsonObject hand = task["hand"].toObject();
    hand["profile"] = profile.isEmpty() ? QDir::cleanPath(kData + "/../../samples/hands/dlr_hit2/dlr_hit2.profile.json")
                                        : profile;
    task["hand"] = hand;
    if (!object.isEmpty())
        task["object"] = object;
    return QJsonDocument(task).toJson();
}

bool isUtf8(const QByteArray& bytes)
{
    QStringDecoder decoder(QStringDecoder::Utf8);
    [[maybe_unused]] const QString text = decoder(bytes);
    return !decoder.hasError();
}

QString describe(const CliRun& r)
{
    return QString("exit %1%2 after %3 ms; stderr:\n%4")
        .arg(r.exitCode)
        .arg(r.finished ? (r.crashed ? " (crashed)" : "") : " (killed: no answer in time)")
        .arg(r.elapsedMs)
        .arg(QString::fromUtf8(r.err.left(2000)));
}

} // namespace

class TestBadInputs : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void taskFiles_data();
    void taskFiles();
    void handFiles_data();
    void handFiles();
    void hugeMeshes_data();
    void hugeMeshes();
    void resultFiles_data();
    void resultFiles();
    void validFilesPass_data();
    void validFilesPass();
    void everyCorpusFileIsTried();

private:
    QTemporaryDir m_dir;
};

void TestBadInputs::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY2(QFile::exists(QStringLiteral(DEXPLAN_CLI)), DEXPLAN_CLI);
}

void TestBadInputs::taskFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("message");
    for (const Case& c : kTaskCases)
        QTest::newRow(c.file) << QString(c.file) << expected(c.message);
}

void TestBadInputs::taskFiles()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, message);
    const CliRun r = runCli({"info", kData + "/" + file});
    QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
    QCOMPARE(r.out, QByteArray());
    QCOMPARE(r.err, message);
    QVERIFY(isUtf8(r.err));
}

void TestBadInputs::handFiles_data()
{
    QTest::addColumn<QString>("profile");
    QTest::addColumn<QByteArray>("message");
    for (const Case& c : kHandCases)
        QTest::newRow(c.file) << QString(c.file) << expected(c.message);
}

void TestBadInputs::handFiles()
{
    // A valid task that names the profile: the profile, its URDF or a mesh it names is at fault.
    QFETCH(QString, profile);
    QFETCH(QByteArray, message);
    const QString task = m_dir.filePath(QString(QTest::currentDataTag()).replace('/', '_'));
    QFile f(task);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(minimalTaskWith(kData + "/" + profile));
    f.close();
    const CliRun r = runCli({"info", task});
    QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
    QCOMPARE(r.out, QByteArray());
    QCOMPARE(r.err, message);
    QVERIFY(isUtf8(r.err));
}

void TestBadInputs::hugeMeshes_data()
{
    // Made here: sparse files take almost no disk. Each must be refused at once, in little memory.
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("head");  // the file's first bytes; the rest is zeros up to size
    QTest::addColumn<qint64>("size");
    QTest::addColumn<QByteArray>("message");
    QByteArray stl(80, ' ');
    stl.replace(0, 16, "binary STL, big ");
    const quint32 facets = 10'000'000;
    stl.append(reinterpret_cast<const char*>(&facets), 4); // little-endian, as on every platform we build for
    QTest::newRow("binary STL declaring 10 million triangles (476 MiB)")
        << "ten_million.stl" << stl << qint64(84) + 50 * qint64(facets)
        << QByteArray("{tmp}/ten_million.stl: mesh has 10000000 triangles, more than the limit of 2000000; decimate it first");
    QByteArray obj = "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\n";
    for (int i = 0; i < 2'000'001; ++i)
        obj += "f 1 2 3\n";
    QTest::newRow("OBJ of 2000001 faces (16 MB)")
        << "two_million.obj" << obj << qint64(obj.size())
        << QByteArray("{tmp}/two_million.obj: mesh has at least 2000001 triangles, more than the limit of 2000000; "
                      "decimate it first");
    const QByteArray ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 3000000\nproperty list uchar int vertex_indices\nend_header\n";
    QTest::newRow("PLY declaring 3 million faces")
        << "three_million.ply" << ply << qint64(ply.size())
        << QByteArray("{tmp}/three_million.ply: mesh has at least 3000000 triangles, more than the limit of 2000000; "
                      "decimate it first");
    QTest::newRow("600 MiB OBJ")
        << "huge.obj" << QByteArray("v 0 0 0\n") << (qint64(600) << 20)
        << QByteArray("{tmp}/huge.obj: mesh file is 600 MiB, more than the limit of 512 MiB; decimate it first");
}

void TestBadInputs::hugeMeshes()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, head);
    QFETCH(qint64, size);
    QFETCH(QByteArray, message);
    const QString mesh = m_dir.filePath(file);
    {
        QFile f(mesh);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(f.write(head), qint64(head.size()));
        QVERIFY(f.resize(size));
    }
    const QString task = m_dir.filePath(file + ".json");
    QFile t(task);
    QVERIFY(t.open(QIODevice::WriteOnly));
    t.write(minimalTaskWith({}, QJsonObject{{"shape", "mesh"}, {"file", mesh}, {"mass", 0.1}}));
    t.close();
    const CliRun r = runCli({"info", task}, 20000, 512);
    QFile::remove(mesh);
    QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
    QCOMPARE(r.err, "dexplan-cli: " + QByteArray(message).replace("{tmp}", QDir::cleanPath(m_dir.path()).toUtf8()) + "\n");
    QVERIFY2(r.elapsedMs < 10000 * reliability::kSlowdown, qPrintable(describe(r)));
}

void TestBadInputs::resultFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("message");  // empty: a file the fuzzer found, see kFuzzedResults
    for (const Case& c : kResultCases)
        QTest::newRow(c.file) << QString(c.file) << expected(c.message);
    for (const auto& [file, found] : kFuzzedResults)
        QTest::newRow(file.c_str()) << QString::fromStdString(file) << QByteArray();
}

void TestBadInputs::resultFiles()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, message);
    const QString in = QDir::cleanPath(kData + "/" + file);
    const QString out = m_dir.filePath("merged.json");
    const CliRun r = runCli({"merge", "-o", out, in});
    if (message.isEmpty())
        message = "dexplan-cli: " + in.toUtf8() + ": " + QByteArray(kFuzzedResults.at(file.toStdString())) + "\n";
    QVERIFY2(r.exitCode == 2, qPrintable(describe(r)));
    QCOMPARE(r.err, message);
    QVERIFY(isUtf8(r.err));
    QVERIFY(!QFile::exists(out));
}

void TestBadInputs::validFilesPass_data()
{
    QTest::addColumn<QString>("file");
    for (const QString& f : kValid)
        if (f.startsWith("tasks/") || f.startsWith("reliability/tasks/"))
            QTest::newRow(qPrintable(f)) << f;
}

void TestBadInputs::validFilesPass()
{
    // The base files the bad ones are made from pass, so each bad file fails for its one defect.
    QFETCH(QString, file);
    const CliRun r = runCli({"info", kData + "/" + file});
    QVERIFY2(r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY(r.out.contains("estimate"));
}

void TestBadInputs::everyCorpusFileIsTried()
{
    std::set<QString> tried(kValid);
    for (const Case& c : kTaskCases)
        tried.insert(c.file);
    for (const Case& c : kHandCases)
        tried.insert(c.file);
    for (const Case& c : kResultCases)
        tried.insert(c.file);
    int files = 0;
    const std::pair<const char*, const char*> folders[] = {{"tasks", "*.json"},
                                                           {"hands", "*.profile.json"},
                                                           {"hands/pkg", "*.profile.json"},
                                                           {"reliability/tasks", "*.json"},
                                                           {"reliability/hands", "*.profile.json"},
                                                           {"reliability/results", "*.json"}};
    for (const auto& [folder, pattern] : folders)
        for (const QString& name : QDir(kData + "/" + folder).entryList({pattern}, QDir::Files)) {
            const QString file = QString(folder) + "/" + name;
            QVERIFY2(tried.count(file), qPrintable(file + " is in the corpus but no row tries it"));
            ++files;
        }
    QCOMPARE(static_cast<std::size_t>(files), std::size(kTaskCases) + std::size(kHandCases) + std::size(kResultCases)
                                                  + kValid.size());
}

QTEST_GUILESS_MAIN(TestBadInputs)
#include "tst_bad_inputs.moc"
