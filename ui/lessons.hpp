// SPDX-License-Identifier: MIT
// Help ▸ Lessons (docs/GUI.md, "Lessons"): short guided steps built on the presets. Each lesson sets up a run
// (a preset with a few parameters changed), a colour mode and the speed, and shows a caption above the view:
// what to watch and what to try. The first one is the app's first demo. The texts claim only what the model
// does in this program (each was watched in a run of the stated set-up; docs/GUI.md lists how).
#pragma once

#include <QString>
#include <QWidget>

#include <functional>
#include <vector>

#include "gran/core/params.hpp"
#include "frame_to_instances.hpp"

class QLabel;
class QListWidget;
class QPushButton;
class QTextBrowser;

namespace ui {

/// A fixed obstacle of a lesson (the scenario's `obstacles`, lessonParams), in units of the run's R.
struct Obstacle {
  double x, z, r;
};

struct Lesson {
  QString title;
  QString caption;                               ///< one or two sentences shown above the view while the lesson runs
  QString details;                               ///< the panel's text: what to point at, what to try, why (rich text)
  QString preset;                                ///< the preset it starts from (also the run's name)
  std::function<void(gran::SimParams&)> adjust;  ///< changes to the preset (may be empty)
  ColorMode color = ColorMode::Speed;
  double realTime = 1.0;                 ///< speed: multiple of real time (<= 0: as fast as possible)
  bool paused = true;                    ///< start paused (the caption says to press Space)
  std::vector<Obstacle> obstacles = {};  ///< fixed obstacles of its scenario (the pillars lesson)
};

/// The lessons, in teaching order (the first is the first demo).
const std::vector<Lesson>& lessons();
/// The lesson's parameters (its preset with `adjust` applied and its obstacles). Throws on an unknown preset.
gran::SimParams lessonParams(const Lesson& l);

/// The caption bar above the view: the current lesson's caption and a Hide button.
class CaptionBar : public QWidget {
  Q_OBJECT
public:
  explicit CaptionBar(QWidget* parent = nullptr);
  void showCaption(const QString& title, const QString& text);
  QString text() const;
  void setDark(bool dark);

private:
  QLabel* m_text;
};

/// The panel of Help ▸ Lessons: the list, the selected lesson's text and "Set up".
class LessonsPanel : public QWidget {
  Q_OBJECT
public:
  explicit LessonsPanel(QWidget* parent = nullptr);
  int current() const;
  void select(int index);

signals:
  /// "Set up" pressed for lesson `index` (MainWindow starts it).
  void setUpRequested(int index);

private:
  QListWidget* m_list;
  QTextBrowser* m_text;
  QPushButton* m_setUp;
};

}  // namespace ui
