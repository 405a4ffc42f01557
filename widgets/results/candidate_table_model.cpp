#include "widgets/results/candidate_table_model.h"

#include "widgets/results/result_roles.h"
#include "widgets/results/result_text.h"

#include <QBrush>
#include <QLocale>
#include <QPalette>

#include <limits>

namespace dexplan::ui {

CandidateTableModel::CandidateTableModel(QObject* parent)
    : QAbstractTableModel(parent)
{
}

void CandidateTableModel::setResult(std::shared_ptr<const PlanResult> result)
{
    beginResetModel();
    m_result = std::move(result);
    endResetModel();
}

const CandidateResult* CandidateTableModel::candidate(int row) const
{
    if (!m_result || row < 0 || row >= int(m_result->candidates.size()))
        return nullptr;
    return &m_result->candidates[std::size_t(row)];
}

int CandidateTableModel::rowCount(const QModelIndex& parent) const
{
    if (parent.isValid() || !m_result)
        return 0;
    return int(m_result->candidates.size());
}

int CandidateTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant CandidateTableModel::data(const QModelIndex& index, int role) const
{
    const CandidateResult* c = index.isValid() ? candidate(index.row()) : nullptr;
    if (!c)
        return {};
    const int column = index.column();
    constexpr double kNone = std::numeric_limits<double>::infinity();
    // A rejected candidate has no meaningful P: its parts stop at the rejection.
    const bool valid = c->valid();

    if (role == CandidateIndexRole)
        return index.row();
    if (role == PoseIndexRole)
        return c->startPose;
    if (role == ViaIndexRole)
        return c->rejectedAtVia;
    if (role == Qt::TextAlignmentRole) {
        if (column == Grasp || column == Valid || column == Reason || column == Detail)
            return QVariant::fromValue(Qt::AlignLeft | Qt::AlignVCenter);
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role == Qt::ForegroundRole && !valid)
        return QBrush(QPalette().color(QPalette::Disabled, QPalette::Text));
    if (role == Qt::ToolTipRole) {
        if (column == Detail || column == Reason)
            return QString::fromStdString(c->detail);
        if (column == StartPose && m_result && c->startPose >= 0 && c->startPose < int(m_result->poses.size())) {
            const StartPoseResult& p = m_result->poses[std::size_t(c->startPose)];
            return tr("position (%1, %2, %3) m, rpy (%4, %5, %6)°")
                .arg(ResultText::metres(p.position.x()), ResultText::metres(p.position.y()),
                     ResultText::metres(p.position.z()), ResultText::degreesFromRad(p.rpy.x()),
                     ResultText::degreesFromRad(p.rpy.y()), ResultText::degreesFromRad(p.rpy.z()));
        }
        return {};
    }

    if (role == SortRole) {
        switch (column) {
        case Rank: return index.row() + 1;
        case StartPose: return c->startPose;
        case Grasp: return QString::fromStdString(c->name);
        case Valid: return valid ? 1 : 0;
        case Penalty: return valid ? c->penalty() : kNone;
        case PartQ: return valid ? c->parts.q : kNone;
        case PartA: return valid ? c->parts.a : kNone;
        case PartFc: return valid ? c->parts.fc : kNone;
        case PartTau: return valid ? c->parts.tau : kNone;
        case Quality: return c->qualityEpsilon;
        case Reason: return int(c->rejection);
        case RejectedAtVia: return c->rejectedAtVia;
        case Detail: return QString::fromStdString(c->detail);
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (column) {
    case Rank: return index.row() + 1;
    case StartPose: return c->startPose;
    case Grasp: return QString::fromStdString(c->name);
    case Valid: return valid ? tr("valid") : tr("rejected");
    case Penalty: return ResultText::penalty(valid ? c->penalty() : kNone);
    case PartQ: return ResultText::penalty(valid ? c->parts.q : kNone);
    case PartA: return ResultText::penalty(valid ? c->parts.a : kNone);
    case PartFc: return ResultText::penalty(valid ? c->parts.fc : kNone);
    case PartTau: return ResultText::penalty(valid ? c->parts.tau : kNone);
    case Quality: return QLocale().toString(c->qualityEpsilon, 'g', 4);
    case Reason: return ResultText::rejection(c->rejection);
    case RejectedAtVia: return c->rejectedAtVia >= 0 ? QVariant(c->rejectedAtVia) : QVariant(QStringLiteral("—"));
    case Detail: return QString::fromStdString(c->detail);
    default: return {};
    }
}

QVariant CandidateTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Rank: return tr("Rank in the result (valid candidates first, by P)");
        case StartPose: return tr("Index of the start pose in the start poses table");
        case Penalty: return tr("P = Σ over via points of P_t (lower is better)");
        case PartQ: return ResultText::penaltyPart(0);
        case PartA: return ResultText::penaltyPart(1);
        case PartFc: return ResultText::penaltyPart(2);
        case PartTau: return ResultText::penaltyPart(3);
        case Quality: return tr("Grasp quality Q_g: radius of the largest ball inside the grasp wrench space");
        case Reason: return tr("The first condition that rejected the candidate");
        case RejectedAtVia: return tr("The via point where it was rejected (— before the motion)");
        default: return {};
        }
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Rank: return tr("Rank");
    case StartPose: return tr("Start pose");
    case Grasp: return tr("Grasp");
    case Valid: return tr("Status");
    case Penalty: return tr("P");
    case PartQ: return tr("w_q·P_q");
    case PartA: return tr("w_a·P_a");
    case PartFc: return tr("w_fc·P_fc");
    case PartTau: return tr("w_τ·P_τ");
    case Quality: return tr("Q_g");
    case Reason: return tr("Rejection");
    case RejectedAtVia: return tr("At via");
    case Detail: return tr("Detail");
    default: return {};
    }
}

CandidateFilterModel::CandidateFilterModel(QObject* parent)
    : QSortFilterProxyModel(parent)
{
    setSortRole(SortRole);
}

void CandidateFilterModel::setValidOnly(bool validOnly)
{
    if (validOnly == m_validOnly)
        return;
    m_validOnly = validOnly;
    invalidateFilter();
}

void CandidateFilterModel::setStartPose(int pose)
{
    if (pose == m_startPose)
        return;
    m_startPose = pose;
    invalidateFilter();
}

bool CandidateFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const QModelIndex index = sourceModel()->index(sourceRow, CandidateTableModel::Valid, sourceParent);
    if (m_validOnly && sourceModel()->data(index, SortRole).toInt() != 1)
        return false;
    if (m_startPose >= 0 && sourceModel()->data(index, PoseIndexRole).toInt() != m_startPose)
        return false;
    return true;
}

} // namespace dexplan::ui
