#pragma once
// The animation timeline: play, pause, step, speed and a scrubbing slider over the frames, with a strip under
// it marking the frames in residual collision before tuning (upper half, orange) and after (lower half, red).
#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace porter::gui {

/// The marker strip (painted with QPainter).
class CollisionStrip : public QWidget {
  Q_OBJECT
public:
  explicit CollisionStrip(QWidget* parent = nullptr);
  /// Per frame: true where it collides; either may be empty (not computed).
  void setMarks(std::vector<bool> before, std::vector<bool> after);
  const std::vector<bool>& before() const { return before_; }
  const std::vector<bool>& after() const { return after_; }
  QSize sizeHint() const override { return {200, 12}; }

protected:
  void paintEvent(QPaintEvent*) override;

private:
  std::vector<bool> before_, after_;
};

class Timeline : public QWidget {
  Q_OBJECT
public:
  explicit Timeline(QWidget* parent = nullptr);

  /// Frames 0..count-1 at `fps`; count 0 disables the timeline. Keeps the current frame when it still exists.
  void setFrames(int count, double fps);
  int frameCount() const { return count_; }
  int frame() const;
  bool playing() const;
  /// Playback speed factor (1: real time).
  double speed() const;
  CollisionStrip* strip() const { return strip_; }

public slots:
  void setFrame(int k);
  void play();
  void pause();
  void stepForward();
  void stepBackward();
  void setSpeed(double factor);

signals:
  void frameChanged(int frame);

private:
  void tick();
  void updateLabel();

  QToolButton *play_, *pause_, *back_, *forward_;
  QSlider* slider_;
  QComboBox* speed_;
  QLabel* label_;
  CollisionStrip* strip_;
  QTimer* timer_;
  int count_ = 0;
  double fps_ = 25;
  double clock_ = 0;  // playback position in frames (fractional at speeds below 1)
};

}  // namespace porter::gui
