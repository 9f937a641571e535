#pragma once
// The frame scrubber: a horizontal QSlider that also marks where each sequence of a training set
// of several begins (a short line across the groove at the sequence's first frame).
#include <QList>
#include <QSlider>

namespace studio {

class SequenceSlider : public QSlider {
    Q_OBJECT
public:
    explicit SequenceSlider(QWidget* parent = nullptr);

    // First frames of the sequences after the first (none: one sequence, nothing drawn).
    void setBoundaries(const QList<int>& firstFrames);
    const QList<int>& boundaries() const { return boundaries_; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QList<int> boundaries_;
};

}  // namespace studio
