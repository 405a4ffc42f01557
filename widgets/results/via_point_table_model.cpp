#include "widgets/results/via_point_table_model.h"

#include "core/model/hand_model.h"
#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"

#include <QLocale>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dexplan::ui {

namespace {

QString joined(const Eigen::VectorXd& v, int decimals, double scale = 1.0)
{
    QStringList parts;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        parts << QLocale().toString(v[i] * scale, 'f', decimals);
    return parts.join(QStringLiteral(", "));
}

QString joinedVec3(const Vec3& v, bool planar, int decimals)
{
    QStringList parts;
    for (int i = 0; i < (planar ? 2 : 3); ++i)
        parts << QLocale().toString(v[i], 'f', decimals);
    return parts.join(QStringLiteral(", "));
}

} // namespace

ViaPointTableModel::ViaPointTableModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void ViaPointTableModel::setResult(std::shared_ptr<const PlanResult> result)
{
    beginResetModel();
    m_result = std::move(result);
    m_candidate = -1;
    endResetModel();
}

void ViaPointTableModel::setCandidate(int candidate)
{
    beginResetModel();
    m_candidate = candidate;
    endResetModel();
}

void ViaPointTableModel::setTorqueLimits(std::vector<std::vector<double>> limits)
{
    beginResetModel();
    m_torqueLimits = std::move(limits);
    endResetModel();
}

std::vector<std::vector<double>> ViaPointTableModel::torqueLimitsOf(const HandModel& hand, const std::vector<int>& fingers)
{
    std::vector<std::vector<double>> limits;
    const auto all = hand.fingers();
    for (int f : fingers) {
        std::vector<double> finger;
        if (f >= 0 && f < int(all.size())) {
            for (const FingerDof& dof : all[std::size_t(f)].dofs)
                finger.push_back(dof.effort);
        }
        limits.push_back(std::move(finger));
    }
    return limits;
}

int ViaPointTableModel::fingerOfColumn(int column)
{
    return column < FirstFingerColumn ? -1 : (column - FirstFingerColumn) / kFingerColumns;
}

int ViaPointTableModel::fingerColumnKind(int column)
{
    return column < FirstFingerColumn ? -1 : (column - FirstFingerColumn) % kFingerColumns;
}

bool ViaPointTableModel::isSpatialOnly(int column)
{
    return column == Z || column == Roll || column == Pitch;
}

const CandidateResult* ViaPointTableModel::current() const
{
    if (!m_result || m_candidate < 0 || m_candidate >= int(m_result->candidates.size()))
        return nullptr;
    return &m_result->candidates[std::size_t(m_candidate)];
}

int ViaPointTableModel::fingerCount() const
{
    if (!m_result)
        return 0;
    int count = int(m_result->fingers.size());
    if (const CandidateResult* c = current()) {
        for (const ViaPointResult& v : c->via)
            count = std::max(count, int(v.fingers.size()));
    }
    return count;
}

double ViaPointTableModel::torqueRatio(int via, int finger) const
{
    const CandidateResult* c = current();
    if (!c || via < 0 || via >= int(c->via.size()) || finger < 0 || finger >= int(m_torqueLimits.size()))
        return -1.0;
    const ViaPointResult& v = c->via[std::size_t(via)];
    if (finger >= int(v.fingers.size()))
        return -1.0;
    const Eigen::VectorXd& tau = v.fingers[std::size_t(finger)].tau;
    const std::vector<double>& limits = m_torqueLimits[std::size_t(finger)];
    if (tau.size() == 0 || std::size_t(tau.size()) != limits.size())
        return -1.0;
    double ratio = 0.0;
    for (Eigen::Index j = 0; j < tau.size(); ++j) {
        if (limits[std::size_t(j)] > 0.0)
            ratio = std::max(ratio, std::abs(tau[j]) / limits[std::size_t(j)]);
    }
    return ratio;
}

int ViaPointTableModel::rowCount(const QModelIndex& parent) const
{
    const CandidateResult* c = current();
    if (parent.isValid() || !c)
        return 0;
    return int(c->via.size());
}

int ViaPointTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : FirstFingerColumn + kFingerColumns * fingerCount();
}

QVariant ViaPointTableModel::data(const QModelIndex& index, int role) const
{
    const CandidateResult* c = current();
    if (!c || !index.isValid() || index.row() >= int(c->via.size()))
        return {};
    const ViaPointResult& v = c->via[std::size_t(index.row())];
    const int column = index.column();
    const bool planar = m_result->planar;

    if (role == ViaIndexRole)
        return index.row();
    if (role == CandidateIndexRole)
        return m_candidate;
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);

    const int finger = fingerOfColumn(column);
    if (finger >= 0) {
        const int kind = fingerColumnKind(column);
        if (finger >= int(v.fingers.size()))
            return {};
        const FingerState& f = v.fingers[std::size_t(finger)];
        if (role == SortRole) {
            switch (kind) {
            case FingerQ: return f.q.size() > 0 ? f.q[0] : 0.0;
            case FingerForce: return f.force_H.norm();
            case FingerTorque: return f.tau.size() > 0 ? f.tau.cwiseAbs().maxCoeff() : 0.0;
            case FingerRatio: return torqueRatio(index.row(), finger);
            default: return {};
            }
        }
        if (role == Qt::ToolTipRole && kind == FingerForce)
            return tr("|f| = %1 N").arg(QLocale().toString(f.force_H.norm(), 'f', 4));
        if (role == Qt::ToolTipRole && kind == FingerQ)
            return tr("β = %1°").arg(ResultText::degreesFromRad(f.beta));
        if (role != Qt::DisplayRole)
            return {};
        switch (kind) {
        case FingerQ: return joined(f.q, 1, 180.0 / std::numbers::pi);
        case FingerForce: return joinedVec3(f.force_H, planar, 3);
        case FingerTorque: return joined(f.tau, 3);
        case FingerRatio: {
            const double ratio = torqueRatio(index.row(), finger);
            return ratio < 0.0 ? QStringLiteral("—") : QLocale().toString(ratio, 'f', 3);
        }
        default: return {};
        }
    }

    const Vec3 p = v.X_HO.translation();
    const Vec3 rpy = rpyFromRotation(v.X_HO.rotation());
    if (role == SortRole) {
        switch (column) {
        case Via: return index.row();
        case X: return p.x();
        case Y: return p.y();
        case Z: return p.z();
        case Roll: return rpy.x();
        case Pitch: return rpy.y();
        case Yaw: return rpy.z();
        case Total: return v.parts.total();
        case PartQ: return v.parts.q;
        case PartA: return v.parts.a;
        case PartFc: return v.parts.fc;
        case PartTau: return v.parts.tau;
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (column) {
    case Via: return index.row();
    case X: return ResultText::metres(p.x());
    case Y: return ResultText::metres(p.y());
    case Z: return ResultText::metres(p.z());
    case Roll: return ResultText::degreesFromRad(rpy.x());
    case Pitch: return ResultText::degreesFromRad(rpy.y());
    case Yaw: return ResultText::degreesFromRad(rpy.z());
    case Total: return ResultText::penalty(v.parts.total());
    case PartQ: return ResultText::penalty(v.parts.q);
    case PartA: return ResultText::penalty(v.parts.a);
    case PartFc: return ResultText::penalty(v.parts.fc);
    case PartTau: return ResultText::penalty(v.parts.tau);
    default: return {};
    }
}

QVariant ViaPointTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    const int finger = fingerOfColumn(section);
    if (finger >= 0) {
        QString name = m_result && finger < int(m_result->fingers.size())
                           ? QString::fromStdString(m_result->fingers[std::size_t(finger)])
                           : tr("finger %1").arg(finger);
        if (role == Qt::ToolTipRole) {
            switch (fingerColumnKind(section)) {
            case FingerQ: return tr("Joint angles of %1's actuated DOFs (degrees)").arg(name);
            case FingerForce: return tr("Force %1 applies on the object, in H (N)").arg(name);
            case FingerTorque: return tr("Joint torques of %1 (N·m)").arg(name);
            case FingerRatio: return tr("Largest |τ_j| / τ_max,j of %1 (above 1 is invalid)").arg(name);
            default: return {};
            }
        }
        if (role != Qt::DisplayRole)
            return {};
        switch (fingerColumnKind(section)) {
        case FingerQ: return tr("%1 q (°)").arg(name);
        case FingerForce: return tr("%1 f (N)").arg(name);
        case FingerTorque: return tr("%1 τ (N·m)").arg(name);
        case FingerRatio: return tr("%1 τ/τ_max").arg(name);
        default: return {};
        }
    }
    const bool planar = m_result && m_result->planar;
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case X: case Y: case Z: return tr("Object position in the hand frame H (m)");
        case Roll: case Pitch: case Yaw: return tr("Object orientation, fixed axes x, y, z (degrees)");
        case Total: return tr("P_t = w_q·P_q + w_a·P_a + w_fc·P_fc + w_τ·P_τ at this via point");
        case PartQ: return ResultText::penaltyPart(0);
        case PartA: return ResultText::penaltyPart(1);
        case PartFc: return ResultText::penaltyPart(2);
        case PartTau: return ResultText::penaltyPart(3);
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Via: return tr("Via");
    case X: return tr("x (m)");
    case Y: return tr("y (m)");
    case Z: return tr("z (m)");
    case Roll: return tr("roll (°)");
    case Pitch: return tr("pitch (°)");
    case Yaw: return planar ? tr("θ (°)") : tr("yaw (°)");
    case Total: return tr("P_t");
    case PartQ: return tr("w_q·P_q");
    case PartA: return tr("w_a·P_a");
    case PartFc: return tr("w_fc·P_fc");
    case PartTau: return tr("w_τ·P_τ");
    default: return {};
    }
}

} // namespace dexplan::ui
