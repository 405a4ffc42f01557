#include "widgets/editors/task_panel.h"

#include "core/model/hand_model.h"
#include "core/model/object_model.h"
#include "core/model/task_io.h"
#include "widgets/editors/number_delegate.h"
#include "widgets/editors/task_commands.h"
#include "widgets/editors/task_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace dexplan::ui {
namespace {

QDoubleSpinBox* makeSpin(double lo, double hi, int decimals, const QString& suffix = {})
{
    auto* spin = new QDoubleSpinBox;
    spin->setRange(lo, hi);
    spin->setDecimals(decimals);
    spin->setSuffix(suffix);
    spin->setKeyboardTracking(false);
    spin->setAccelerated(true);
    return spin;
}

// The new value for a field shown scaled in a spin box: the field's exact value unless the user
// moved the spin box away from what it showed.
double edited(const QDoubleSpinBox* spin, double current, double scale = 1.0)
{
    const double shown = std::round(current * scale * std::pow(10.0, spin->decimals())) / std::pow(10.0, spin->decimals());
    return spin->value() == shown ? current : spin->value() / scale;
}

void setSpin(QDoubleSpinBox* spin, double value)
{
    const QSignalBlocker block(spin);
    spin->setValue(value);
}

QLabel* hintLabel(const QString& text)
{
    auto* label = new QLabel(text);
    label->setWordWrap(true);
    label->setForegroundRole(QPalette::PlaceholderText);
    return label;
}

const char* const kAxes[3] = {"x", "y", "z"};

} // namespace

TaskPanel::TaskPanel(TaskDocument* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildTaskGroup());
    layout->addWidget(buildHandGroup());
    layout->addWidget(buildObjectGroup());
    layout->addWidget(buildProblemGroup());
    layout->addWidget(buildStartPosesGroup());
    layout->addWidget(buildRegionGroup());
    layout->addWidget(buildGraspGroup());
    layout->addWidget(buildContactGroup());
    layout->addWidget(buildPlannerGroup());
    layout->addStretch(1);

    connect(document, &TaskDocument::changed, this, [this](TaskParts parts) { refresh(unsigned(parts.toInt())); });
    connect(document, &TaskDocument::modelsChanged, this, [this] { refresh(unsigned(TaskPart::All)); });
    refresh(unsigned(TaskPart::All));
}

// --- building ----------------------------------------------------------------------------------

TaskPanel::~TaskPanel()
{
    // Destroying a window closes it, which takes the focus out of a line edit: its editingFinished
    // would then reach commitInfo on a panel already destroyed down to its QWidget part.
    m_name->disconnect(this);
    m_description->disconnect(this);
}

QWidget* TaskPanel::buildTaskGroup()
{
    auto* group = new QGroupBox(tr("General"));
    auto* form = new QFormLayout(group);
    m_name = new QLineEdit;
    m_description = new QLineEdit;
    m_description->setPlaceholderText(tr("What the task is about"));
    form->addRow(tr("Name:"), m_name);
    form->addRow(tr("Description:"), m_description);
    connect(m_name, &QLineEdit::editingFinished, this, &TaskPanel::commitInfo);
    connect(m_description, &QLineEdit::editingFinished, this, &TaskPanel::commitInfo);
    return group;
}

QWidget* TaskPanel::buildHandGroup()
{
    auto* group = new QGroupBox(tr("Hand"));
    auto* layout = new QVBoxLayout(group);
    auto* row = new QHBoxLayout;
    m_handFile = new QLabel;
    m_handFile->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* choose = new QPushButton(tr("Choose…"));
    choose->setToolTip(tr("Choose a hand profile (*.profile.json) or drop one on the window"));
    row->addWidget(m_handFile, 1);
    row->addWidget(choose);
    layout->addLayout(row);
    m_handInfo = hintLabel({});
    layout->addWidget(m_handInfo);
    layout->addWidget(new QLabel(tr("Used fingers:")));
    auto* fingers = new QWidget;
    m_fingerGrid = new QGridLayout(fingers);
    m_fingerGrid->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(fingers);
    connect(choose, &QPushButton::clicked, this, &TaskPanel::chooseHandProfile);
    return group;
}

QWidget* TaskPanel::buildObjectGroup()
{
    auto* group = new QGroupBox(tr("Object"));
    auto* form = new QFormLayout(group);
    m_objectKind = new QComboBox;
    m_objectKind->addItem(tr("Mesh"), int(ObjectKind::Mesh));
    m_objectKind->addItem(tr("Box"), int(ObjectKind::Box));
    m_objectKind->addItem(tr("Rectangle (planar)"), int(ObjectKind::Rectangle));
    m_objectKind->addItem(tr("Sphere"), int(ObjectKind::Sphere));
    m_objectKind->addItem(tr("Cylinder"), int(ObjectKind::Cylinder));
    form->addRow(tr("Shape:"), m_objectKind);

    auto* meshRow = new QWidget;
    auto* meshLayout = new QHBoxLayout(meshRow);
    meshLayout->setContentsMargins(0, 0, 0, 0);
    m_meshFile = new QLabel;
    m_meshButton = new QPushButton(tr("Choose…"));
    m_meshButton->setToolTip(tr("Choose a mesh (STL, OBJ, PLY, DAE) or drop one on the window"));
    meshLayout->addWidget(m_meshFile, 1);
    meshLayout->addWidget(m_meshButton);
    auto* meshLabel = new QLabel(tr("Mesh:"));
    form->addRow(meshLabel, meshRow);
    m_meshRows = {meshLabel, meshRow};

    auto* sizeRow = new QWidget;
    auto* sizeLayout = new QHBoxLayout(sizeRow);
    sizeLayout->setContentsMargins(0, 0, 0, 0);
    for (std::size_t i = 0; i < 3; ++i) {
        m_size[i] = makeSpin(0.0, 1e5, 2);
        m_size[i]->setToolTip(tr("Full extent along %1 in mm").arg(QLatin1String(kAxes[i])));
        sizeLayout->addWidget(m_size[i]);
        connect(m_size[i], &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitObject);
    }
    auto* sizeLabel = new QLabel(tr("Size (mm):"));
    form->addRow(sizeLabel, sizeRow);
    m_sizeRows = {sizeLabel, sizeRow};
    m_radius = makeSpin(0.0, 1e5, 2, tr(" mm"));
    auto* radiusLabel = new QLabel(tr("Radius:"));
    form->addRow(radiusLabel, m_radius);
    m_radiusRows = {radiusLabel, m_radius};
    m_length = makeSpin(0.0, 1e5, 2, tr(" mm"));
    auto* lengthLabel = new QLabel(tr("Length:"));
    form->addRow(lengthLabel, m_length);
    m_lengthRows = {lengthLabel, m_length};
    m_mass = makeSpin(0.0, 1e4, 4, tr(" kg"));
    m_mass->setSpecialValueText(tr("from volume"));
    m_mass->setToolTip(tr("Mass in kg; 0 takes it from the volume and the density"));
    form->addRow(tr("Mass:"), m_mass);
    m_spacing = makeSpin(0.01, 1e4, 2, tr(" mm"));
    m_spacing->setToolTip(tr("Spacing of the point shell's samples"));
    form->addRow(tr("Shell spacing:"), m_spacing);
    m_objectInfo = hintLabel({});
    form->addRow(m_objectInfo);

    connect(m_objectKind, &QComboBox::activated, this, &TaskPanel::commitObject);
    connect(m_meshButton, &QPushButton::clicked, this, &TaskPanel::chooseObjectMesh);
    for (QDoubleSpinBox* spin : {m_radius, m_length, m_mass, m_spacing})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitObject);
    return group;
}

QWidget* TaskPanel::buildProblemGroup()
{
    auto* group = new QGroupBox(tr("Problem"));
    auto* layout = new QVBoxLayout(group);
    m_problem = new QComboBox;
    m_problem->addItem(tr("1: fixed start pose, rank the grasps"), 1);
    m_problem->addItem(tr("2: fixed grasp, search the start poses"), 2);
    m_problem->addItem(tr("3: search start poses and grasps"), 3);
    m_problem->setToolTip(tr("Which of the three planning problems to solve"));
    layout->addWidget(m_problem);
    connect(m_problem, &QComboBox::activated, this, [this](int row) {
        const int problem = m_problem->itemData(row).toInt();
        if (problem != m_document->task().problem)
            m_document->undoStack()->push(new SetProblemCommand(m_document, problem));
    });
    return group;
}

QWidget* TaskPanel::buildContactGroup()
{
    auto* group = new QGroupBox(tr("Contact and penalties"));
    auto* form = new QFormLayout(group);
    m_mu = makeSpin(0.0, 10.0, 3);
    m_mu->setSingleStep(0.05);
    m_mu->setToolTip(tr("Friction coefficient μ; the friction cone's half-angle is atan μ"));
    form->addRow(tr("Friction μ:"), m_mu);
    m_coneEdges = new QSpinBox;
    m_coneEdges->setRange(2, 64);
    m_coneEdges->setKeyboardTracking(false);
    m_coneEdges->setToolTip(tr("Edges s of the linearised friction cone (spatial tasks)"));
    m_coneEdgesLabel = new QLabel(tr("Cone edges:"));
    form->addRow(m_coneEdgesLabel, m_coneEdges);
    m_forceModel = new QComboBox;
    m_forceModel->addItem(tr("Minimum norm (paper)"), int(ForceModel::MinNorm));
    m_forceModel->addItem(tr("Inside the friction cones"), int(ForceModel::Friction));
    m_forceModel->setToolTip(tr("How contact forces balancing the load are found"));
    form->addRow(tr("Contact forces:"), m_forceModel);
    m_lambdaQ = makeSpin(0.0, 1e4, 2);
    m_lambdaQ->setToolTip(tr("λ_q, the steepness of the joint limit penalty"));
    form->addRow(tr("λ joint limits:"), m_lambdaQ);
    m_lambdaA = makeSpin(0.0, 1e4, 2);
    m_lambdaA->setToolTip(tr("λ_a, the steepness of the normal direction penalty"));
    form->addRow(tr("λ normal direction:"), m_lambdaA);
    auto* rhoRow = new QWidget;
    auto* rhoLayout = new QHBoxLayout(rhoRow);
    rhoLayout->setContentsMargins(0, 0, 0, 0);
    m_autoTorqueScale = new QCheckBox(tr("automatic"));
    m_autoTorqueScale->setToolTip(tr("ρ = the largest distance from the CM to the point shell"));
    m_torqueScale = makeSpin(0.001, 1e6, 2, tr(" mm"));
    rhoLayout->addWidget(m_autoTorqueScale);
    rhoLayout->addWidget(m_torqueScale, 1);
    form->addRow(tr("Torque scale ρ:"), rhoRow);

    connect(m_mu, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitContact);
    connect(m_coneEdges, &QSpinBox::valueChanged, this, &TaskPanel::commitContact);
    connect(m_forceModel, &QComboBox::activated, this, [this](int row) {
        const auto model = ForceModel(m_forceModel->itemData(row).toInt());
        if (model != m_document->task().forceModel)
            m_document->undoStack()->push(new SetForceModelCommand(m_document, model));
    });
    for (QDoubleSpinBox* spin : {m_lambdaQ, m_lambdaA, m_torqueScale})
        connect(spin, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitPenalty);
    connect(m_autoTorqueScale, &QCheckBox::toggled, this, &TaskPanel::commitPenalty);
    return group;
}

QWidget* TaskPanel::buildStartPosesGroup()
{
    m_startPosesGroup = new QGroupBox(tr("Start poses"));
    auto* layout = new QVBoxLayout(m_startPosesGroup);
    layout->addWidget(hintLabel(tr("The object's poses at the start of the motion (centre of mass in mm, orientation in degrees).")));
    m_startPoses = new QTableWidget(0, 6);
    m_startPoses->setHorizontalHeaderLabels({tr("x (mm)"), tr("y (mm)"), tr("z (mm)"), tr("Roll (°)"), tr("Pitch (°)"), tr("Yaw (°)")});
    m_startPoses->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_startPoses->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_startPoses->setSelectionMode(QAbstractItemView::SingleSelection);
    m_startPoses->setItemDelegate(new NumberDelegate(4, -1e7, 1e7, m_startPoses));
    m_startPoses->setMinimumHeight(110);
    layout->addWidget(m_startPoses);
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add"));
    add->setToolTip(tr("Add a start pose (a copy of the selected one)"));
    auto* remove = new QToolButton;
    remove->setText(tr("Delete"));
    remove->setToolTip(tr("Delete the selected start pose"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addLayout(buttons);
    connect(add, &QToolButton::clicked, this, [this] {
        const auto& poses = m_document->task().startPoses;
        const int current = currentStartPose();
        Pose pose = current >= 0 ? poses[std::size_t(current)] : m_document->designPose();
        m_document->undoStack()->push(new AddStartPoseCommand(m_document, pose));
        m_startPoses->selectRow(int(m_document->task().startPoses.size()) - 1);
    });
    connect(remove, &QToolButton::clicked, this, [this] {
        const int current = currentStartPose();
        if (current >= 0)
            m_document->undoStack()->push(new RemoveStartPoseCommand(m_document, current));
    });
    // Queued: the refresh after the edit replaces the table's items, the edited one included.
    connect(m_startPoses, &QTableWidget::cellChanged, this, &TaskPanel::commitStartPose, Qt::QueuedConnection);
    connect(m_startPoses, &QTableWidget::currentCellChanged, this,
            [this](int row) { emit currentStartPoseChanged(row); });
    return m_startPosesGroup;
}

QWidget* TaskPanel::buildRegionGroup()
{
    m_regionGroup = new QGroupBox(tr("Start region"));
    auto* layout = new QVBoxLayout(m_regionGroup);
    m_regionAutomatic = new QCheckBox(tr("Automatic (the fingers' workspace, grown by the object)"));
    layout->addWidget(m_regionAutomatic);
    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(QStringLiteral("x")), 0, 1, Qt::AlignCenter);
    grid->addWidget(new QLabel(QStringLiteral("y")), 0, 2, Qt::AlignCenter);
    grid->addWidget(new QLabel(QStringLiteral("z")), 0, 3, Qt::AlignCenter);
    const QString boxRows[3] = {tr("Min (mm)"), tr("Max (mm)"), tr("Step (mm)")};
    for (int r = 0; r < 3; ++r) {
        grid->addWidget(new QLabel(boxRows[r]), r + 1, 0);
        for (int c = 0; c < 3; ++c) {
            auto* spin = makeSpin(r == 2 ? 0.001 : -1e7, 1e7, 2);
            m_regionBox[std::size_t(3 * r + c)] = spin;
            grid->addWidget(spin, r + 1, c + 1);
            connect(spin, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitRegion);
        }
    }
    grid->addWidget(new QLabel(tr("Roll")), 4, 1, Qt::AlignCenter);
    grid->addWidget(new QLabel(tr("Pitch")), 4, 2, Qt::AlignCenter);
    grid->addWidget(new QLabel(tr("Yaw")), 4, 3, Qt::AlignCenter);
    const QString angleRows[4] = {tr("Min (°)"), tr("Max (°)"), tr("Step (°)"), tr("Base (°)")};
    for (int r = 0; r < 4; ++r) {
        grid->addWidget(new QLabel(angleRows[r]), r + 5, 0);
        for (int c = 0; c < 3; ++c) {
            auto* spin = makeSpin(r == 2 ? 0.0 : -360.0, 360.0, 2);
            m_regionAngles[std::size_t(3 * r + c)] = spin;
            grid->addWidget(spin, r + 5, c + 1);
            connect(spin, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitRegion);
        }
    }
    m_regionAngles[6]->setToolTip(tr("0: one orientation"));
    layout->addLayout(grid);
    m_regionCount = hintLabel({});
    layout->addWidget(m_regionCount);
    connect(m_regionAutomatic, &QCheckBox::toggled, this, &TaskPanel::commitRegion);
    return m_regionGroup;
}

QWidget* TaskPanel::buildGraspGroup()
{
    m_graspGroup = new QGroupBox(tr("Grasps"));
    auto* layout = new QVBoxLayout(m_graspGroup);
    auto* enumerateRow = new QHBoxLayout;
    m_enumerate = new QCheckBox(tr("Enumerate from the point shell"));
    m_enumerate->setToolTip(tr("Try every combination of feasible shell points instead of the given grasps"));
    m_stride = new QSpinBox;
    m_stride->setRange(1, 1000);
    m_stride->setPrefix(tr("every "));
    m_stride->setKeyboardTracking(false);
    m_stride->setToolTip(tr("Use every k-th feasible point per finger"));
    enumerateRow->addWidget(m_enumerate, 1);
    enumerateRow->addWidget(m_stride);
    layout->addLayout(enumerateRow);

    m_grasps = new QListWidget;
    m_grasps->setMaximumHeight(110);
    layout->addWidget(m_grasps);
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add"));
    add->setToolTip(tr("Add a grasp; then pick its contacts on the object"));
    m_removeGrasp = new QToolButton;
    m_removeGrasp->setText(tr("Delete"));
    m_removeGrasp->setToolTip(tr("Delete the selected grasp"));
    buttons->addWidget(add);
    buttons->addWidget(m_removeGrasp);
    buttons->addStretch();
    layout->addLayout(buttons);
    layout->addWidget(hintLabel(tr("Contacts of the selected grasp (in the object frame, mm). Pick places one by clicking on the object.")));
    m_contacts = new QTableWidget(0, 3);
    m_contacts->setHorizontalHeaderLabels({tr("Finger"), tr("Point (mm)"), QString()});
    m_contacts->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_contacts->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    m_contacts->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_contacts->verticalHeader()->hide();
    m_contacts->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_contacts->setMinimumHeight(80);
    layout->addWidget(m_contacts);

    connect(add, &QToolButton::clicked, this, &TaskPanel::addGrasp);
    connect(m_removeGrasp, &QToolButton::clicked, this, &TaskPanel::removeGrasp);
    connect(m_grasps, &QListWidget::currentRowChanged, this, [this](int row) {
        m_removeGrasp->setEnabled(row >= 0);
        refreshContacts();
        emit currentGraspChanged(row);
    });
    connect(m_grasps, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int row = m_grasps->row(item);
        const std::string name = item->text().trimmed().toStdString();
        // The refresh that follows the edit rebuilds the list: not while the item is being edited.
        QMetaObject::invokeMethod(this, [this, row, name] {
            if (row < 0 || row >= int(m_document->task().grasps.size()))
                return;
            CandidateGrasp grasp = m_document->task().grasps[std::size_t(row)];
            if (name.empty() || name == grasp.name) {
                refreshGrasps();
                return;
            }
            grasp.name = name;
            m_document->undoStack()->push(new SetGraspCommand(m_document, row, grasp));
        }, Qt::QueuedConnection);
    });
    connect(m_enumerate, &QCheckBox::toggled, this, &TaskPanel::commitGraspEnumeration);
    connect(m_stride, &QSpinBox::valueChanged, this, &TaskPanel::commitGraspEnumeration);
    return m_graspGroup;
}

QWidget* TaskPanel::buildPlannerGroup()
{
    auto* group = new QGroupBox(tr("Planner"));
    auto* form = new QFormLayout(group);
    m_mapResolution = makeSpin(0.01, 1e5, 3, tr(" mm"));
    m_mapResolution->setToolTip(tr("Voxel size of the reachability maps"));
    form->addRow(tr("Map resolution:"), m_mapResolution);
    m_topK = new QSpinBox;
    m_topK->setRange(1, 100000);
    m_topK->setKeyboardTracking(false);
    m_topK->setToolTip(tr("Best candidates kept per start pose"));
    form->addRow(tr("Candidates kept:"), m_topK);
    m_tolerance = makeSpin(0.0, 1e4, 4, tr(" mm"));
    m_tolerance->setToolTip(tr("Distance below which hand and object count as colliding"));
    form->addRow(tr("Collision tolerance:"), m_tolerance);
    connect(m_mapResolution, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitPlanner);
    connect(m_topK, &QSpinBox::valueChanged, this, &TaskPanel::commitPlanner);
    connect(m_tolerance, &QDoubleSpinBox::valueChanged, this, &TaskPanel::commitPlanner);
    return group;
}

// --- refreshing from the document --------------------------------------------------------------

void TaskPanel::refresh(unsigned parts)
{
    const Task& task = m_document->task();
    if (parts & unsigned(TaskPart::Info)) {
        const QSignalBlocker a(m_name), b(m_description);
        m_name->setText(QString::fromStdString(task.name));
        m_description->setText(QString::fromStdString(task.description));
        m_description->setToolTip(m_description->text());
        m_description->setCursorPosition(0);
    }
    if (parts & unsigned(TaskPart::Hand | TaskPart::Fingers))
        refreshFingers();
    if (parts & unsigned(TaskPart::Object))
        refreshObject();
    if (parts & unsigned(TaskPart::Problem)) {
        const QSignalBlocker block(m_problem);
        m_problem->setCurrentIndex(m_problem->findData(task.problem));
        m_startPosesGroup->setVisible(task.problem == 1);
        m_regionGroup->setVisible(task.problem != 1);
        // Problem 2 takes given grasps only; 1 and 3 may enumerate.
        m_enumerate->setVisible(task.problem != 2);
        m_stride->setVisible(task.problem != 2);
    }
    if (parts & unsigned(TaskPart::Parameters | TaskPart::Hand)) {
        setSpin(m_mu, task.mu);
        const QSignalBlocker a(m_coneEdges), b(m_forceModel), c(m_autoTorqueScale), d(m_topK);
        m_coneEdges->setValue(task.coneEdges);
        m_coneEdges->setVisible(!task.planar());
        m_coneEdgesLabel->setVisible(!task.planar());
        m_forceModel->setCurrentIndex(m_forceModel->findData(int(task.forceModel)));
        setSpin(m_lambdaQ, task.lambdaQ);
        setSpin(m_lambdaA, task.lambdaA);
        m_autoTorqueScale->setChecked(!task.torqueScale.has_value());
        m_torqueScale->setEnabled(task.torqueScale.has_value());
        const double rho = task.torqueScale.value_or(m_document->object() ? m_document->object()->maxRadius() : 0.0);
        setSpin(m_torqueScale, rho * 1000.0);
        setSpin(m_mapResolution, task.mapResolution * 1000.0);
        m_topK->setValue(task.topK);
        setSpin(m_tolerance, task.collisionTolerance * 1000.0);
    }
    if (parts & unsigned(TaskPart::Object) && !(parts & unsigned(TaskPart::Parameters))) {
        if (!task.torqueScale && m_document->object())
            setSpin(m_torqueScale, m_document->object()->maxRadius() * 1000.0);
    }
    if (parts & unsigned(TaskPart::StartPoses))
        refreshStartPoses();
    if (parts & unsigned(TaskPart::Region | TaskPart::Hand))
        refreshRegion();
    if (parts & unsigned(TaskPart::Grasps | TaskPart::Fingers | TaskPart::Hand)) {
        const QSignalBlocker a(m_enumerate), b(m_stride);
        m_enumerate->setChecked(task.enumerateGrasps);
        m_stride->setValue(task.graspStride);
        m_stride->setEnabled(task.enumerateGrasps);
        refreshGrasps();
    }
}

void TaskPanel::refreshFingers()
{
    const Task& task = m_document->task();
    const HandModel* hand = m_document->hand();
    m_handFile->setText(task.handProfile.empty() ? tr("(none)")
                                                 : QString::fromStdString(task.handProfile.filename().string()));
    m_handFile->setToolTip(QString::fromStdString(task.handProfile.string()));
    if (hand) {
        int dofs = 0;
        for (const Finger& f : hand->fingers())
            dofs += f.dofCount();
        m_handInfo->setText(tr("%1: %n finger(s), %2 joints, %3", nullptr, int(hand->fingers().size()))
                                .arg(QString::fromStdString(hand->name()))
                                .arg(dofs)
                                .arg(hand->planar() ? tr("planar") : tr("spatial")));
    } else {
        m_handInfo->setText(m_document->modelErrors());
    }
    // Rebuild the boxes only for another hand: a box's own toggle leads here and must survive it.
    std::vector<std::string> names;
    if (hand)
        for (const Finger& f : hand->fingers())
            names.push_back(f.name);
    bool same = names.size() == m_fingerBoxes.size();
    for (std::size_t f = 0; same && f < names.size(); ++f)
        same = m_fingerBoxes[f]->text() == QString::fromStdString(names[f]);
    if (!same) {
        for (QCheckBox* box : m_fingerBoxes)
            box->deleteLater();
        m_fingerBoxes.clear();
    }
    if (!hand)
        return;
    const auto fingers = hand->fingers();
    for (std::size_t f = 0; f < fingers.size(); ++f) {
        const bool used = std::find(task.fingers.begin(), task.fingers.end(), fingers[f].name) != task.fingers.end();
        if (same) {
            const QSignalBlocker block(m_fingerBoxes[f]);
            m_fingerBoxes[f]->setChecked(used);
            continue;
        }
        auto* box = new QCheckBox(QString::fromStdString(fingers[f].name));
        box->setChecked(used);
        box->setToolTip(tr("%n joint(s), fingertip radius %1 mm", nullptr, fingers[f].dofCount())
                            .arg(fingers[f].tipRadius * 1000.0, 0, 'g', 3));
        m_fingerGrid->addWidget(box, int(f) / 3, int(f) % 3);
        connect(box, &QCheckBox::toggled, this, &TaskPanel::commitFingers);
        m_fingerBoxes.push_back(box);
    }
}

void TaskPanel::refreshObject()
{
    const ObjectSpec& spec = m_document->task().object;
    {
        const QSignalBlocker block(m_objectKind);
        m_objectKind->setCurrentIndex(m_objectKind->findData(int(spec.kind)));
    }
    m_meshFile->setText(spec.mesh.empty() ? tr("(none)") : QString::fromStdString(spec.mesh.filename().string()));
    m_meshFile->setToolTip(QString::fromStdString(spec.mesh.string()));
    for (std::size_t i = 0; i < 3; ++i)
        setSpin(m_size[i], spec.size[Eigen::Index(i)] * 1000.0);
    setSpin(m_radius, spec.radius * 1000.0);
    setSpin(m_length, spec.length * 1000.0);
    setSpin(m_mass, spec.mass);
    setSpin(m_spacing, spec.spacing * 1000.0);
    const bool box = spec.kind == ObjectKind::Box || spec.kind == ObjectKind::Rectangle;
    for (QWidget* w : m_sizeRows)
        w->setVisible(box);
    for (QWidget* w : m_radiusRows)
        w->setVisible(spec.kind == ObjectKind::Sphere || spec.kind == ObjectKind::Cylinder);
    for (QWidget* w : m_lengthRows)
        w->setVisible(spec.kind == ObjectKind::Cylinder);
    for (QWidget* w : m_meshRows)
        w->setVisible(spec.kind == ObjectKind::Mesh);
    if (const ObjectModel* object = m_document->object()) {
        const Vec3 extent = object->bounds().sizes() * 1000.0;
        m_objectInfo->setText(tr("%1 × %2 × %3 mm, %4 kg, %n shell point(s)", nullptr, int(object->shell().size()))
                                  .arg(extent.x(), 0, 'g', 4)
                                  .arg(extent.y(), 0, 'g', 4)
                                  .arg(extent.z(), 0, 'g', 4)
                                  .arg(object->mass(), 0, 'g', 4));
    } else {
        m_objectInfo->setText(m_document->modelErrors());
    }
}

void TaskPanel::refreshStartPoses()
{
    const auto& poses = m_document->task().startPoses;
    const QSignalBlocker block(m_startPoses);
    const int current = m_startPoses->currentRow();
    m_startPoses->setRowCount(int(poses.size()));
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Vec3 p = poses[i].translation() * 1000.0;
        const Vec3 rpy = rpyFromRotation(poses[i].linear());
        for (int c = 0; c < 6; ++c) {
            const double value = c < 3 ? p[c] : radToDeg(rpy[c - 3]);
            auto* item = new QTableWidgetItem;
            item->setData(Qt::EditRole, std::abs(value) < 1e-9 ? 0.0 : value);
            item->setData(Qt::DisplayRole, QString::number(std::abs(value) < 1e-9 ? 0.0 : value, 'f', 2));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_startPoses->setItem(int(i), c, item);
        }
    }
    const bool planar = m_document->task().planar();
    m_startPoses->setColumnHidden(2, planar);
    m_startPoses->setColumnHidden(3, planar);
    m_startPoses->setColumnHidden(4, planar);
    if (current >= 0 && current < int(poses.size()))
        m_startPoses->setCurrentCell(current, 0);
}

void TaskPanel::refreshRegion()
{
    const Task& task = m_document->task();
    const StartRegion& region = task.region;
    {
        const QSignalBlocker block(m_regionAutomatic);
        m_regionAutomatic->setChecked(region.automatic);
    }
    const Vec3 rows[3] = {region.min, region.max, region.step};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            setSpin(m_regionBox[std::size_t(3 * r + c)], rows[r][c] * 1000.0);
            m_regionBox[std::size_t(3 * r + c)]->setEnabled(r == 2 || !region.automatic);
        }
    const Vec3 angles[4] = {region.rpyMin, region.rpyMax, region.rpyStep, region.orientation};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c)
            setSpin(m_regionAngles[std::size_t(3 * r + c)], radToDeg(angles[r][c]));
    const bool planar = task.planar();
    // The plane allows x, y and yaw only.
    for (int r = 0; r < 3; ++r)
        m_regionBox[std::size_t(3 * r + 2)]->setEnabled(!planar && (r == 2 || !region.automatic));
    for (int r = 0; r < 4; ++r) {
        m_regionAngles[std::size_t(3 * r)]->setEnabled(!planar);
        m_regionAngles[std::size_t(3 * r + 1)]->setEnabled(!planar);
    }
    const std::size_t orientations = regionOrientationCount(region);
    if (region.automatic)
        m_regionCount->setText(tr("%n orientation(s) at each position of the automatic box", nullptr, int(orientations)));
    else
        m_regionCount->setText(tr("%1 positions × %2 orientations = %3 start poses")
                                   .arg(regionPositionCount(region))
                                   .arg(orientations)
                                   .arg(regionPositionCount(region) * orientations));
}

void TaskPanel::refreshGrasps()
{
    const auto& grasps = m_document->task().grasps;
    QSignalBlocker block(m_grasps);
    const int current = m_grasps->currentRow();
    m_grasps->clear();
    for (const CandidateGrasp& grasp : grasps) {
        auto* item = new QListWidgetItem(QString::fromStdString(grasp.name));
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        item->setToolTip(tr("%n contact(s); double-click to rename", nullptr, int(grasp.contacts.size())));
        m_grasps->addItem(item);
    }
    if (!grasps.empty())
        m_grasps->setCurrentRow(std::clamp(current, 0, int(grasps.size()) - 1));
    m_removeGrasp->setEnabled(m_grasps->currentRow() >= 0);
    block.unblock();
    refreshContacts();
    // Listeners learn of a selection the refresh changed (the list was rebuilt silently).
    if (m_grasps->currentRow() != current)
        emit currentGraspChanged(m_grasps->currentRow());
}

void TaskPanel::refreshContacts()
{
    const Task& task = m_document->task();
    const int g = m_grasps->currentRow();
    m_contacts->setRowCount(0);
    if (g < 0 || g >= int(task.grasps.size()))
        return;
    const CandidateGrasp& grasp = task.grasps[std::size_t(g)];
    // One row per used finger, then contacts of fingers that are not used (kept, shown greyed).
    std::vector<std::string> fingers = task.fingers;
    for (const CandidateContact& c : grasp.contacts)
        if (std::find(fingers.begin(), fingers.end(), c.finger) == fingers.end())
            fingers.push_back(c.finger);
    m_contacts->setRowCount(int(fingers.size()));
    for (std::size_t r = 0; r < fingers.size(); ++r) {
        const auto it = std::find_if(grasp.contacts.begin(), grasp.contacts.end(),
                                     [&](const CandidateContact& c) { return c.finger == fingers[r]; });
        auto* name = new QTableWidgetItem(QString::fromStdString(fingers[r]));
        auto* point = new QTableWidgetItem;
        if (it != grasp.contacts.end()) {
            const Vec3 p = it->point * 1000.0;
            point->setText(task.planar() ? QStringLiteral("%1, %2").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1)
                                         : QStringLiteral("%1, %2, %3").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1));
            if (it->normal)
                point->setToolTip(tr("Inward normal (%1, %2, %3)")
                                      .arg(it->normal->x(), 0, 'g', 3)
                                      .arg(it->normal->y(), 0, 'g', 3)
                                      .arg(it->normal->z(), 0, 'g', 3));
        } else {
            point->setText(tr("not placed"));
        }
        m_contacts->setItem(int(r), 0, name);
        m_contacts->setItem(int(r), 1, point);
        auto* pick = new QToolButton;
        pick->setText(tr("Pick"));
        pick->setToolTip(tr("Click on the object to place the contact of %1").arg(QString::fromStdString(fingers[r])));
        const QString finger = QString::fromStdString(fingers[r]);
        connect(pick, &QToolButton::clicked, this, [this, g, finger] { emit pickContactRequested(g, finger); });
        m_contacts->setCellWidget(int(r), 2, pick);
    }
}

// --- committing edits --------------------------------------------------------------------------

void TaskPanel::commitInfo()
{
    const TaskInfo info{m_name->text().toStdString(), m_description->text().toStdString()};
    if (info.name == m_document->task().name && info.description == m_document->task().description)
        return;
    m_document->undoStack()->push(new SetTaskInfoCommand(m_document, info));
}

void TaskPanel::commitFingers()
{
    std::vector<std::string> fingers;
    const HandModel* hand = m_document->hand();
    if (!hand)
        return;
    // Keep the task's order for fingers that stay, append new ones in the hand's order.
    for (const std::string& name : m_document->task().fingers) {
        const int f = hand->fingerIndex(name);
        if (f >= 0 && f < int(m_fingerBoxes.size()) && m_fingerBoxes[std::size_t(f)]->isChecked())
            fingers.push_back(name);
    }
    for (std::size_t f = 0; f < m_fingerBoxes.size(); ++f) {
        const std::string& name = hand->fingers()[f].name;
        if (m_fingerBoxes[f]->isChecked() && std::find(fingers.begin(), fingers.end(), name) == fingers.end())
            fingers.push_back(name);
    }
    if (fingers != m_document->task().fingers)
        m_document->undoStack()->push(new SetFingersCommand(m_document, fingers));
}

void TaskPanel::commitObject()
{
    ObjectSpec spec = m_document->task().object;
    spec.kind = ObjectKind(m_objectKind->currentData().toInt());
    for (std::size_t i = 0; i < 3; ++i)
        spec.size[Eigen::Index(i)] = edited(m_size[i], spec.size[Eigen::Index(i)], 1000.0);
    spec.radius = edited(m_radius, spec.radius, 1000.0);
    spec.length = edited(m_length, spec.length, 1000.0);
    spec.mass = edited(m_mass, spec.mass);
    spec.spacing = edited(m_spacing, spec.spacing, 1000.0);
    if (spec == m_document->task().object)
        return;
    m_document->undoStack()->push(new SetObjectCommand(m_document, spec));
}

void TaskPanel::commitContact()
{
    const Task& task = m_document->task();
    // In the plane the cone always has two edges and the spin box is hidden: keep the task's value.
    const Friction friction{edited(m_mu, task.mu), task.planar() ? task.coneEdges : m_coneEdges->value()};
    if (friction == Friction{task.mu, task.coneEdges})
        return;
    m_document->undoStack()->push(new SetFrictionCommand(m_document, friction));
}

void TaskPanel::commitPenalty()
{
    const Task& task = m_document->task();
    PenaltyParameters parameters{edited(m_lambdaQ, task.lambdaQ), edited(m_lambdaA, task.lambdaA), task.torqueScale};
    if (m_autoTorqueScale->isChecked()) {
        parameters.torqueScale.reset();
    } else {
        const double current = task.torqueScale.value_or(m_document->object() ? m_document->object()->maxRadius() : 0.0);
        parameters.torqueScale = edited(m_torqueScale, current, 1000.0);
    }
    if (parameters == PenaltyParameters{task.lambdaQ, task.lambdaA, task.torqueScale})
        return;
    m_document->undoStack()->push(new SetPenaltyParametersCommand(m_document, parameters));
}

void TaskPanel::commitRegion()
{
    StartRegion region = m_document->task().region;
    region.automatic = m_regionAutomatic->isChecked();
    Vec3* rows[3] = {&region.min, &region.max, &region.step};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            (*rows[r])[c] = edited(m_regionBox[std::size_t(3 * r + c)], (*rows[r])[c], 1000.0);
    Vec3* angles[4] = {&region.rpyMin, &region.rpyMax, &region.rpyStep, &region.orientation};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c) {
            QDoubleSpinBox* spin = m_regionAngles[std::size_t(3 * r + c)];
            const double current = (*angles[r])[c];
            const double shown = std::round(radToDeg(current) * 100.0) / 100.0;
            if (spin->value() != shown)
                (*angles[r])[c] = degToRad(spin->value());
        }
    if (region == m_document->task().region)
        return;
    m_document->undoStack()->push(new SetStartRegionCommand(m_document, region));
}

void TaskPanel::commitGraspEnumeration()
{
    const GraspEnumeration enumeration{m_enumerate->isChecked(), m_stride->value()};
    if (enumeration == GraspEnumeration{m_document->task().enumerateGrasps, m_document->task().graspStride})
        return;
    m_document->undoStack()->push(new SetGraspEnumerationCommand(m_document, enumeration));
}

void TaskPanel::commitPlanner()
{
    const Task& task = m_document->task();
    const PlannerSettings settings{edited(m_mapResolution, task.mapResolution, 1000.0), m_topK->value(),
                                   edited(m_tolerance, task.collisionTolerance, 1000.0)};
    if (settings == PlannerSettings{task.mapResolution, task.topK, task.collisionTolerance})
        return;
    m_document->undoStack()->push(new SetPlannerSettingsCommand(m_document, settings));
}

void TaskPanel::commitStartPose(int row, int column)
{
    const auto& poses = m_document->task().startPoses;
    if (row < 0 || row >= int(poses.size()) || column < 0 || column >= 6)
        return;
    const QTableWidgetItem* item = m_startPoses->item(row, column);
    if (!item)
        return;
    bool ok = false;
    const double value = item->data(Qt::EditRole).toDouble(&ok);
    if (!ok || !std::isfinite(value))
        return;
    Pose pose = poses[std::size_t(row)];
    if (column < 3) {
        pose.translation()[column] = value / 1000.0;
    } else {
        Vec3 rpy = rpyFromRotation(pose.linear());
        rpy[column - 3] = degToRad(value);
        pose.linear() = rotationFromRpy(rpy);
    }
    if (pose.matrix() == poses[std::size_t(row)].matrix())
        return;
    m_document->undoStack()->push(new SetStartPoseCommand(m_document, row, pose));
}

// --- actions -----------------------------------------------------------------------------------

int TaskPanel::currentGrasp() const
{
    return m_grasps->currentRow();
}

void TaskPanel::setCurrentGrasp(int index)
{
    m_grasps->setCurrentRow(index);
}

int TaskPanel::currentStartPose() const
{
    return m_startPoses->currentRow();
}

void TaskPanel::addGrasp()
{
    const auto& grasps = m_document->task().grasps;
    // The next free letter-like name: A, B, … Z, G27, G28, …
    QString name;
    for (int i = 0;; ++i) {
        name = i < 26 ? QString(QChar('A' + i)) : QStringLiteral("G%1").arg(i + 1);
        const bool taken = std::any_of(grasps.begin(), grasps.end(),
                                       [&](const CandidateGrasp& g) { return g.name == name.toStdString(); });
        if (!taken)
            break;
    }
    m_document->undoStack()->push(new AddGraspCommand(m_document, CandidateGrasp{name.toStdString(), {}}));
    m_grasps->setCurrentRow(int(m_document->task().grasps.size()) - 1);
}

void TaskPanel::removeGrasp()
{
    const int row = m_grasps->currentRow();
    if (row >= 0 && row < int(m_document->task().grasps.size()))
        m_document->undoStack()->push(new RemoveGraspCommand(m_document, row));
}

void TaskPanel::chooseHandProfile()
{
    const QString start = QString::fromStdString(m_document->task().handProfile.parent_path().string());
    const QString file = QFileDialog::getOpenFileName(this, tr("Choose a hand profile"), start,
                                                      tr("Hand profiles (*.json);;All files (*)"));
    if (file.isEmpty())
        return;
    auto choice = handChoiceFor(file.toStdString(), m_document->task().fingers);
    if (!choice) {
        QMessageBox::warning(this, tr("Hand profile"), tr("Cannot use this hand profile:\n%1")
                                 .arg(QString::fromStdString(choice.error().toString())));
        return;
    }
    m_document->undoStack()->push(new SetHandCommand(m_document, *choice));
}

void TaskPanel::chooseObjectMesh()
{
    const QString start = QString::fromStdString(m_document->task().object.mesh.parent_path().string());
    const QString file = QFileDialog::getOpenFileName(this, tr("Choose an object mesh"), start,
                                                      tr("Meshes (*.stl *.obj *.ply *.dae *.off);;All files (*)"));
    if (file.isEmpty())
        return;
    ObjectSpec spec = m_document->task().object;
    spec.kind = ObjectKind::Mesh;
    spec.mesh = file.toStdString();
    m_document->undoStack()->push(new SetObjectCommand(m_document, spec));
}

} // namespace dexplan::ui
