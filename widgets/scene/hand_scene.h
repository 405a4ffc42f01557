#pragma once

#include "core/geometry/pose.h"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

class SoSeparator;
class SoSwitch;
class SoTransform;

namespace dexplan {
class HandModel;
}

namespace dexplan::ui {

/// How a hand is drawn.
struct HandSceneOptions {
    bool collisionShapes = false; ///< draw collision shapes instead of visual ones
    bool skeleton = false;        ///< draw joint axes and link segments (for thin planar links)
    std::vector<int> usedFingers; ///< highlighted fingertips (all if empty); others drawn dimmed
};

/// The Coin scene of a hand at any configuration: every link body posed by forward kinematics,
/// a fingertip sphere per finger (tagged "tip_<finger>"), link bodies tagged "link_<link>".
/// Owns its root (referenced); the hand must outlive it.
class HandScene {
public:
    HandScene(const HandModel& hand, const HandSceneOptions& options = {});
    ~HandScene();

    HandScene(const HandScene&) = delete;
    HandScene& operator=(const HandScene&) = delete;

    SoSeparator* root() const { return m_root; }

    /// Poses the fingers; q has one entry per finger (its DOFs); missing or wrongly sized entries
    /// leave that finger at the middle of its joint ranges.
    void setConfiguration(const std::vector<Eigen::VectorXd>& q);

    /// Poses one finger at DOF values q.
    void setFingerConfiguration(int finger, const Eigen::VectorXd& q);

    /// The current DOF values of a finger.
    const Eigen::VectorXd& fingerConfiguration(int finger) const { return m_q.at(std::size_t(finger)); }

    /// The pose (in H) the scene gives a link now; identity for an unknown link.
    Pose linkPose(std::string_view link) const;

    /// Radius of the drawn fingertip spheres (at least a visible fraction of the hand's size), m.
    double displayTipRadius(int finger) const;

    /// A length scale of the hand (m): the largest finger reach, for sizing markers.
    double scale() const { return m_scale; }

private:
    struct Node {
        std::string link;
        int finger = -1;
        int chainIndex = -1;
        SoTransform* transform = nullptr;
        Pose X_HL = Pose::Identity();
    };

    void update(int finger);

    const HandModel& m_hand;
    HandSceneOptions m_options;
    SoSeparator* m_root = nullptr;
    std::vector<Node> m_nodes;
    std::vector<Eigen::VectorXd> m_q;
    std::vector<SoTransform*> m_tipTransforms;
    std::vector<SoSeparator*> m_skeletons;
    double m_scale = 0.1;
};

} // namespace dexplan::ui
