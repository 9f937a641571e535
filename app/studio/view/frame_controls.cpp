#include "view/frame_controls.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <algorithm>

#include "view/scene_controller.h"
#include "view/sequence_slider.h"

namespace studio {

namespace {
constexpr int kPlaybackFps = 25;
}

FrameControls::FrameControls(QWidget* parent) : QWidget(parent) {
    modeBox_ = new QComboBox(this);
    modeBox_->setObjectName(QStringLiteral("viewModeBox"));
    for (int m = 0; m < kViewModeCount; ++m) modeBox_->addItem(viewModeLabel(static_cast<ViewMode>(m)), m);
    modeBox_->setToolTip(tr("What the view shows (Ctrl+1 to Ctrl+4)"));

    dragButton_ = new QToolButton(this);
    dragButton_->setObjectName(QStringLiteral("dragToolButton"));
    dragButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    playButton_ = new QToolButton(this);
    playButton_->setObjectName(QStringLiteral("playButton"));
    playButton_->setCheckable(true);
    playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    playButton_->setToolTip(tr("Play / pause (Space)"));
    slider_ = new SequenceSlider(this);
    slider_->setObjectName(QStringLiteral("frameSlider"));
    slider_->setRange(0, 0);
    label_ = new QLabel(this);
    label_->setMinimumWidth(90);
    playTimer_ = new QTimer(this);
    playTimer_->setInterval(1000 / kPlaybackFps);

    auto* bar = new QHBoxLayout(this);
    bar->setContentsMargins(0, 0, 0, 0);
    bar->addWidget(new QLabel(tr("Show"), this));
    bar->addWidget(modeBox_);
    bar->addWidget(dragButton_);
    bar->addSpacing(12);
    bar->addWidget(playButton_);
    bar->addWidget(slider_, 1);
    bar->addWidget(label_);

    connect(modeBox_, &QComboBox::activated, this,
            [this](int index) { emit viewModeRequested(static_cast<ViewMode>(modeBox_->itemData(index).toInt())); });
    connect(slider_, &QSlider::valueChanged, this, &FrameControls::frameRequested);
    connect(playButton_, &QToolButton::toggled, this, &FrameControls::playingRequested);
    connect(playTimer_, &QTimer::timeout, this, [this]() {
        const int frames = scene_ ? scene_->frameCount() : 0;
        if (frames > 1) emit frameRequested((scene_->frame() + 1) % frames);
    });
}

void FrameControls::setDragAction(QAction* action) { dragButton_->setDefaultAction(action); }

bool FrameControls::isPlaying() const { return playTimer_->isActive(); }

void FrameControls::setPlaying(bool playing) {
    if (playing) {
        playTimer_->start();
    } else {
        playTimer_->stop();
    }
    const QSignalBlocker block(playButton_);
    playButton_->setChecked(playing);
    playButton_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void FrameControls::showModes(const QList<bool>& available, ViewMode current) {
    auto* model = qobject_cast<QStandardItemModel*>(modeBox_->model());
    for (int m = 0; m < kViewModeCount && m < available.size(); ++m)
        if (model) model->item(m)->setEnabled(available[m]);
    const QSignalBlocker block(modeBox_);
    modeBox_->setCurrentIndex(static_cast<int>(current));
}

void FrameControls::showFrames(int frameCount, int frame, bool framed, const QList<int>& sequenceStarts) {
    {
        const QSignalBlocker block(slider_);
        slider_->setRange(0, std::max(0, frameCount - 1));
        slider_->setValue(frame);
    }
    slider_->setEnabled(frameCount > 1);
    playButton_->setEnabled(frameCount > 1);
    label_->setText(frameCount > 0 ? tr("frame %1 / %2").arg(frame).arg(frameCount - 1) : QString());
    label_->setEnabled(framed);
    slider_->setBoundaries(sequenceStarts);
}

}  // namespace studio
