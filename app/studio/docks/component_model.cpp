#include "docks/component_model.h"

#include <algorithm>

#include "document/document.h"
#include "document/weight_range.h"

namespace studio {

ComponentModel::ComponentModel(Document* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
    rows_ = document_->hasResult() ? document_->result()->componentCount() : 0;
    connect(document_, &Document::resultChanged, this, [this]() {
        beginResetModel();
        rows_ = document_->hasResult() ? document_->result()->componentCount() : 0;
        endResetModel();
    });
    connect(document_, &Document::weightsChanged, this, &ComponentModel::onWeightsChanged);
}

int ComponentModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }

int ComponentModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ComponentModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rows_ || !document_->hasResult()) return {};
    const ResultBundle& result = *document_->result();
    const int k = index.row();
    const bool dg = result.perTriangle();
    const size_t i = static_cast<size_t>(k);
    auto percent = [](double share) { return QStringLiteral("%1 %").arg(100.0 * share, 0, 'f', 1); };
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case IndexColumn: return k;
            case SupportColumn: return QStringLiteral("%1 %").arg(100.0 * result.supportShare[static_cast<size_t>(k)], 0, 'f', 1);
            case Support1pctColumn: return percent(result.support1pct[i]);
            case MovingShareColumn: return result.dead[i] ? tr("dead") : percent(result.movingShare[i]);
            case PeakColumn: return QString::number(result.peakMagnitude[static_cast<size_t>(k)], 'g', 4);
            case WeightColumn: return QString::number(document_->weights()[k], 'f', 3);
            default: return {};
        }
    }
    if (role == Qt::EditRole && index.column() == WeightColumn) return document_->weights()[k];
    if (role == Qt::UserRole) {  // raw numbers, for sorting and tests
        switch (index.column()) {
            case IndexColumn: return k;
            case SupportColumn: return result.supportShare[static_cast<size_t>(k)];
            case Support1pctColumn: return result.support1pct[i];
            case MovingShareColumn: return result.movingShare[i];
            case PeakColumn: return result.peakMagnitude[static_cast<size_t>(k)];
            case WeightColumn: return document_->weights()[k];
            default: return {};
        }
    }
    if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole) {
        switch (index.column()) {
            case SupportColumn: return tr("Share of the mesh's %1 where the component is non-zero").arg(dg ? tr("triangles") : tr("vertices"));
            case Support1pctColumn:
                return tr("Share of the mesh's %1 where the component's magnitude reaches 1 % of its peak").arg(dg ? tr("triangles") : tr("vertices"));
            case MovingShareColumn:
                return tr("Share of the vertices that the component alone at weight 1 (as in the edited pose) moves by more than 1 % "
                          "of the rest mesh's bounding-box diagonal; dead: it moves none that far");
            case PeakColumn:
                return dg ? tr("Largest |q| over the triangles (rotation vector and stretch, dimensionless)")
                          : tr("Largest vertex displacement |d| (normalised units: longest bounding-box side = 1)");
            case WeightColumn: return tr("Weight in the edited pose (double-click to type a value)");
            default: return {};
        }
    }
    return {};
}

QVariant ComponentModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    const bool dg = !document_->hasResult() || document_->result()->perTriangle();
    switch (section) {
        case IndexColumn: return tr("#");
        case SupportColumn: return tr("Support");
        case Support1pctColumn: return tr("Support 1%");
        case MovingShareColumn: return tr("Moving");
        case PeakColumn: return dg ? tr("Peak |q|") : tr("Peak |d|");
        case WeightColumn: return tr("Weight");
        default: return {};
    }
}

Qt::ItemFlags ComponentModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == WeightColumn) f |= Qt::ItemIsEditable;
    return f;
}

bool ComponentModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.column() != WeightColumn || role != Qt::EditRole) return false;
    bool ok = false;
    const double w = value.toDouble(&ok);
    if (!ok) return false;
    document_->setWeight(index.row(), std::clamp(w, kMinWeight, kMaxWeight));
    return true;
}

void ComponentModel::onWeightsChanged(int component) {
    if (rows_ == 0) return;
    if (component < 0) {
        emit dataChanged(index(0, WeightColumn), index(rows_ - 1, WeightColumn));
    } else if (component < rows_) {
        emit dataChanged(index(component, WeightColumn), index(component, WeightColumn));
    }
}

}  // namespace studio
