#include "gui/timeline.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace porter::gui {

namespace {
constexpr int kTickMs = 40;  // playback timer period; frames advance by elapsed time × fps × speed
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
}  // namespace

CollisionStrip::CollisionStrip(QWidget* parent) : QWidget(parent) {
  setObjectName("collisionStrip");
  setMinimumHeight(10);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void CollisionStrip::setMarks(std::vector<bool> before, std::vector<bool> after) {
  before_ = std::move(before);
  after_ = std::move(after);
  update();
}

void CollisionStrip::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(235, 235, 235));
  const int h = height() / 2;
  auto draw = [&](const std::vector<bool>& marks, int y, const QColor& colour) {
    const int n = static_cast<int>(marks.size());
    if (n == 0) return;
    for (int k = 0; k < n; ++k) {
      if (!marks[k]) continue;
      // Each frame gets at least a pixel, so a lone colliding frame of a long animation still shows.
      const int x0 = static_cast<int>(std::floor(double(k) * width() / n));
      const int x1 = std::max(x0 + 1, static_cast<int>(std::floor(double(k + 1) * width() / n)));
      p.fillRect(x0, y, x1 - x0, h, colour);
    }
  };
  draw(before_, 0, QColor(240, 150, 30));
  draw(after_, h, QColor(220, 20, 20));
}

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  setObjectName("timeline");
  auto button = [this](QStyle::StandardPixmap icon, const QString& tip, const char* name) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    b->setObjectName(name);
    return b;
  };
  back_ = button(QStyle::SP_MediaSeekBackward, tr("Previous frame"), "stepBackward");
  play_ = button(QStyle::SP_MediaPlay, tr("Play"), "play");
  pause_ = button(QStyle::SP_MediaPause, tr("Pause"), "pause");
  forward_ = button(QStyle::SP_MediaSeekForward, tr("Next frame"), "stepForward");
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("frameSlider");
  speed_ = new QComboBox(this);
  speed_->setObjectName("speed");
  for (double s : kSpeeds) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(2);
  label_ = new QLabel(this);
  label_->setObjectName("frameLabel");
  label_->setMinimumWidth(150);
  strip_ = new CollisionStrip(this);
  timer_ = new QTimer(this);
  timer_->setInterval(kTickMs);

  auto* row = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{back_, play_, pause_, forward_}) row->addWidget(w);
  auto* track = new QVBoxLayout;
  track->setSpacing(1);
  track->addWidget(slider_);
  track->addWidget(strip_);
  row->addLayout(track, 1);
  row->addWidget(speed_);
  row->addWidget(label_);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(4, 2, 4, 2);
  outer->addLayout(row);

  connect(play_, &QToolButton::clicked, this, &Timeline::play);
  connect(pause_, &QToolButton::clicked, this, &Timeline::pause);
  connect(back_, &QToolButton::clicked, this, &Timeline::stepBackward);
  connect(forward_, &QToolButton::clicked, this, &Timeline::stepForward);
  connect(timer_, &QTimer::timeout, this, &Timeline::tick);
  connect(slider_, &QSlider::valueChanged, this, [this](int k) {
    if (!timer_->isActive()) clock_ = k;
    updateLabel();
    emit frameChanged(k);
  });
  setFrames(0, 25);
}

void Timeline::setFrames(int count, double fps) {
  pause();
  count_ = std::max(0, count);
  fps_ = fps > 0 ? fps : 25;
  const int keep = std::min(slider_->value(), std::max(0, count_ - 1));
  const QSignalBlocker block(slider_);
  slider_->setRange(0, std::max(0, count_ - 1));
  slider_->setValue(keep);
  clock_ = keep;
  for (QWidget* w : std::initializer_list<QWidget*>{back_, play_, pause_, forward_, slider_, speed_})
    w->setEnabled(count_ > 0);
  if (count_ == 0) strip_->setMarks({}, {});
  updateLabel();
}

int Timeline::frame() const { return slider_->value(); }
bool Timeline::playing() const { return timer_->isActive(); }
double Timeline::speed() const { return speed_->currentData().toDouble(); }

void Timeline::setFrame(int k) { slider_->setValue(std::clamp(k, 0, std::max(0, count_ - 1))); }

void Timeline::play() {
  if (count_ < 2) return;
  if (frame() >= count_ - 1) setFrame(0);  // play again from the start
  clock_ = frame();
  timer_->start();
}

void Timeline::pause() { timer_->stop(); }
void Timeline::stepForward() {
  pause();
  setFrame(frame() + 1);
}
void Timeline::stepBackward() {
  pause();
  setFrame(frame() - 1);
}

void Timeline::setSpeed(double factor) {
  int best = 0;
  for (int i = 0; i < speed_->count(); ++i)
    if (std::abs(speed_->itemData(i).toDouble() - factor) < std::abs(speed_->itemData(best).toDouble() - factor)) best = i;
  speed_->setCurrentIndex(best);
}

void Timeline::tick() {
  clock_ += kTickMs / 1000.0 * fps_ * speed();
  const int k = std::min(count_ - 1, static_cast<int>(std::floor(clock_)));
  if (k != frame()) setFrame(k);
  if (k >= count_ - 1) pause();
}

void Timeline::updateLabel() {
  if (count_ == 0) {
    label_->setText(tr("no animation"));
    return;
  }
  label_->setText(tr("frame %1 / %2  (%3 s)").arg(frame()).arg(count_ - 1).arg(frame() / fps_, 0, 'f', 2));
}

}  // namespace porter::gui
