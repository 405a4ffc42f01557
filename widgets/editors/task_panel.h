#pragma once

#include <QWidget>

#include <array>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QToolButton;

namespace dexplan::ui {

class TaskDocument;

/// The task's settings: name, hand and used fingers, object, problem kind, contact and penalty
/// parameters, the start poses (Problem 1) or start region (Problems 2, 3), the candidate grasps
/// with their contacts, and planner settings. Every edit is an undo command on the document.
class TaskPanel : public QWidget {
    Q_OBJECT
public:
    explicit TaskPanel(TaskDocument* document, QWidget* parent = nullptr);
    ~TaskPanel() override;

    /// The grasp selected in the grasp list, -1 if none.
    int currentGrasp() const;
    void setCurrentGrasp(int index);

    /// The given start pose selected in the table (Problem 1), -1 if none.
    int currentStartPose() const;

    // Parts, for tests and for the main window's shortcuts.
    QComboBox* problemBox() const { return m_problem; }
    QDoubleSpinBox* muBox() const { return m_mu; }
    QListWidget* graspList() const { return m_grasps; }
    const std::vector<QCheckBox*>& fingerBoxes() const { return m_fingerBoxes; }

public slots:
    void addGrasp();
    void removeGrasp();
    void chooseHandProfile();
    void chooseObjectMesh();

signals:
    /// The user asked to place the contact of a finger of a grasp by clicking on the object.
    void pickContactRequested(int grasp, const QString& finger);
    void currentGraspChanged(int grasp);
    void currentStartPoseChanged(int pose);

private:
    QWidget* buildTaskGroup();
    QWidget* buildHandGroup();
    QWidget* buildObjectGroup();
    QWidget* buildProblemGroup();
    QWidget* buildContactGroup();
    QWidget* buildStartPosesGroup();
    QWidget* buildRegionGroup();
    QWidget* buildGraspGroup();
    QWidget* buildPlannerGroup();

    void refresh(unsigned parts);
    void refreshFingers();
    void refreshObject();
    void refreshStartPoses();
    void refreshRegion();
    void refreshGrasps();
    void refreshContacts();

    void commitInfo();
    void commitFingers();
    void commitObject();
    void commitContact();
    void commitPenalty();
    void commitRegion();
    void commitGraspEnumeration();
    void commitPlanner();
    void commitStartPose(int row, int column);

    TaskDocument* m_document;

    QLineEdit* m_name = nullptr;
    QLineEdit* m_description = nullptr;

    QLabel* m_handFile = nullptr;
    QLabel* m_handInfo = nullptr;
    QGridLayout* m_fingerGrid = nullptr;
    std::vector<QCheckBox*> m_fingerBoxes;

    QComboBox* m_objectKind = nullptr;
    QLabel* m_meshFile = nullptr;
    QPushButton* m_meshButton = nullptr;
    std::array<QDoubleSpinBox*, 3> m_size{};
    QDoubleSpinBox* m_radius = nullptr;
    QDoubleSpinBox* m_length = nullptr;
    QDoubleSpinBox* m_mass = nullptr;
    QDoubleSpinBox* m_spacing = nullptr;
    QLabel* m_objectInfo = nullptr;
    std::vector<QWidget*> m_sizeRows, m_radiusRows, m_lengthRows, m_meshRows;

    QComboBox* m_problem = nullptr;

    QDoubleSpinBox* m_mu = nullptr;
    QSpinBox* m_coneEdges = nullptr;
    QLabel* m_coneEdgesLabel = nullptr;
    QComboBox* m_forceModel = nullptr;
    QDoubleSpinBox* m_lambdaQ = nullptr;
    QDoubleSpinBox* m_lambdaA = nullptr;
    QCheckBox* m_autoTorqueScale = nullptr;
    QDoubleSpinBox* m_torqueScale = nullptr;

    QGroupBox* m_startPosesGroup = nullptr;
    QTableWidget* m_startPoses = nullptr;

    QGroupBox* m_regionGroup = nullptr;
    QCheckBox* m_regionAutomatic = nullptr;
    std::array<QDoubleSpinBox*, 9> m_regionBox{};      // min x y z, max x y z, step x y z (mm)
    std::array<QDoubleSpinBox*, 12> m_regionAngles{};  // rpy min, max, step, base (°)
    QLabel* m_regionCount = nullptr;

    QGroupBox* m_graspGroup = nullptr;
    QCheckBox* m_enumerate = nullptr;
    QSpinBox* m_stride = nullptr;
    QListWidget* m_grasps = nullptr;
    QToolButton* m_removeGrasp = nullptr;
    QTableWidget* m_contacts = nullptr;

    QDoubleSpinBox* m_mapResolution = nullptr;
    QSpinBox* m_topK = nullptr;
    QDoubleSpinBox* m_tolerance = nullptr;
};

} // namespace dexplan::ui
