#include "widgets/results/start_pose_table_model.h"

#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"

#include <QBrush>
#include <QPalette>


namespace dexplan::ui {

StartPoseTableModel::StartPoseTableModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void StartPoseTableModel::setResult(std::shared_ptr<const PlanResult> result)
{
    beginResetModel();
    m_result = std::move(result);
    endResetModel();
}

bool StartPoseTableModel::isSpatialOnly(int column)
{
    return column == Z || column == Roll || column == Pitch;
}

int StartPoseTableModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() || !m_result)
        return 0;
    return int(m_result->poses.size());
}

int StartPoseTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant StartPoseTableModel::data(const QModelIndex& index, int role) const
{
    if (!m_result || !index.isValid() || index.row() >= int(m_result->poses.size()))
        return {};
    const StartPoseResult& pose = m_result->poses[std::size_t(index.row())];
    const int column = index.column();
    const CandidateResult* best = nullptr;
    if (pose.bestCandidate >= 0 && pose.bestCandidate < int(m_result->candidates.size()))
        best = &m_result->candidates[std::size_t(pose.bestCandidate)];

    if (role == PoseIndexRole)
        return index.row();
    if (role == CandidateIndexRole)
        return pose.bestCandidate;
    if (role == Qt::TextAlignmentRole) {
        if (column == Set || column == BestGrasp || column == Reason)
            return QVariant::fromValue(Qt::AlignLeft | Qt::AlignVCenter);
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role == Qt::ToolTipRole && column == Set)
        return pose.evaluated ? ResultText::poseSet(pose.set) : tr("The run stopped before this pose");
    if (role == Qt::ToolTipRole && column == Reason)
        return QString::fromStdString(pose.detail);
    if (role == Qt::ForegroundRole && pose.set != PoseSet::XFinal)
        return QBrush(QPalette().color(QPalette::Disabled, QPalette::Text));

    if (role == SortRole) {
        switch (column) {
        case Index: return index.row();
        case X: return pose.position.x();
        case Y: return pose.position.y();
        case Z: return pose.position.z();
        case Roll: return pose.rpy.x();
        case Pitch: return pose.rpy.y();
        case Yaw: return pose.rpy.z();
        case Set: return int(pose.set);
        case BestPenalty: return pose.bestPenalty;
        case BestGrasp: return best ? QString::fromStdString(best->name) : QString();
        case ValidGrasps: return pose.validCandidates;
        case Reason: return pose.evaluated ? int(pose.rejection) : -1;
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (column) {
    case Index: return index.row();
    case X: return ResultText::metres(pose.position.x());
    case Y: return ResultText::metres(pose.position.y());
    case Z: return ResultText::metres(pose.position.z());
    case Roll: return ResultText::degreesFromRad(pose.rpy.x());
    case Pitch: return ResultText::degreesFromRad(pose.rpy.y());
    case Yaw: return ResultText::degreesFromRad(pose.rpy.z());
    case Set: return pose.evaluated ? ResultText::poseSetSymbol(pose.set) : QStringLiteral("—");
    case BestPenalty: return ResultText::penalty(pose.bestPenalty);
    case BestGrasp: return best ? QString::fromStdString(best->name) : QStringLiteral("—");
    case ValidGrasps: return tr("%1 of %2").arg(pose.validCandidates).arg(pose.evaluatedCandidates);
    case Reason: {
        if (!pose.evaluated)
            return tr("not evaluated (stopped)");
        if (pose.rejection == Rejection::None)
            return QString();
        QString text = ResultText::rejection(pose.rejection);
        if (pose.rejectedAtVia >= 0)
            text += tr(" at via point %1").arg(pose.rejectedAtVia);
        return text;
    }
    default: return {};
    }
}

QVariant StartPoseTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    const bool planar = m_result && m_result->planar;
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case X: case Y: case Z: return tr("Object position in the hand frame H (m)");
        case Roll: case Pitch: case Yaw: return tr("Object orientation, fixed axes x, y, z (degrees)");
        case Set: return tr("The most the pose reached: X ⊇ X_reach ⊇ X_feas ⊇ X_final");
        case BestPenalty: return tr("Lowest penalty P over the valid grasps (lower is better)");
        case ValidGrasps: return tr("Valid grasps of those evaluated");
        case Reason: return tr("Without a valid grasp: why the grasp that got furthest failed");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Index: return tr("#");
    case X: return tr("x (m)");
    case Y: return tr("y (m)");
    case Z: return tr("z (m)");
    case Roll: return tr("roll (°)");
    case Pitch: return tr("pitch (°)");
    case Yaw: return planar ? tr("θ (°)") : tr("yaw (°)");
    case Set: return tr("Set");
    case BestPenalty: return tr("Best P");
    case BestGrasp: return tr("Best grasp");
    case ValidGrasps: return tr("Valid grasps");
    case Reason: return tr("Why none");
    default: return {};
    }
}

} // namespace dexplan::ui
