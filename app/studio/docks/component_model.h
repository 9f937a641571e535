#pragma once
// One row per component of the document's result: index, support (share of the mesh), support at
// 1% of the peak, moving share (vertices the component alone moves by > 1% of the diagonal; "dead"
// when none), peak magnitude (|q| per triangle for deformation gradients, |d| per vertex for vertex
// SPLOCS), and the component's weight in the edited pose (editable within document/weight_range.h;
// edits go to the Document).
#include <QAbstractTableModel>

namespace studio {

class Document;

class ComponentModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { IndexColumn, SupportColumn, Support1pctColumn, MovingShareColumn, PeakColumn, WeightColumn, ColumnCount };

    explicit ComponentModel(Document* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

private:
    void onWeightsChanged(int component);

    Document* document_;
    int rows_ = 0;
};

}  // namespace studio
