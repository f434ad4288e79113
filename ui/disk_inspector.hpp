// SPDX-License-Identifier: MIT
// Click a disk (docs/GUI.md, "Inspecting a disk"): the Inspector dock shows its id, position, velocity, spin and
// cluster from the frame shown, and its contacts with overlaps and forces from the engine (gran::contactsOf, run
// on the sim thread between batches; live state only). The view rings the disk and, with Follow on, traces its
// path (unwrapped across the periodic seam, drawn so that its newest point sits on the disk).
#pragma once

#include <QPointF>
#include <QTimer>
#include <QWidget>

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "gran/core/frame.hpp"
#include "gran/core/inspect.hpp"

class QCheckBox;
class QLabel;
class QPainter;

namespace ui {

class SimController;
class ViewportWidget;
struct ViewTransform;

class DiskInspector : public QWidget {
  Q_OBJECT
public:
  DiskInspector(SimController* c, ViewportWidget* view, QWidget* parent = nullptr);

  /// Selects mobile disk `index` (-1: none). Clears the trace.
  void select(int index);
  int selected() const { return m_index; }
  void setFollow(bool on);
  bool following() const;
  /// The panel's text (tests).
  QString text() const;
  /// The trace so far, unwrapped [m].
  const std::vector<QPointF>& trace() const { return m_trace; }
  /// Contacts last received from the engine for the selected disk.
  const std::vector<gran::DiskContact>& contacts() const { return m_contacts; }
  /// How the panel names a contact's partner: "disk 12", "bed disk 3", "obstacle 0" (the fixed disks after the
  /// bed, numbered from 0), "wall 0 (floor)" or "wall 1 (lid)".
  static QString partnerName(const gran::DiskContact& c, int bedDisks, const gran::Frame& f);
  /// Reads the frame shown and asks the engine for the contacts (also done by a 4 Hz timer).
  void refresh();

  /// The mobile disk under a world point (periodic in x), or -1.
  static int pick(const gran::Frame& f, QPointF world);
  /// Paints the ring and the trace (ViewportWidget's annotation).
  void paint(QPainter& p, const ViewTransform& t, QSizeF size, const gran::Frame& f) const;

signals:
  void selectionChanged(int index);

private:
  void onFrame(const gran::Frame& f);

  SimController* m_controller;
  ViewportWidget* m_view;
  QLabel* m_text;
  QCheckBox* m_follow;
  QTimer m_timer;
  int m_index = -1;
  std::vector<QPointF> m_trace;
  double m_unwrap = 0;  // multiples of L added to keep the trace continuous [m]
  std::uint64_t m_lastSerial = 0;
  std::int64_t m_lastStep = -1;
  /// What the engine answers: the contacts, and where the bed ends among the fixed disks (bed, then obstacles).
  struct Answer {
    std::vector<gran::DiskContact> contacts;
    int bedDisks = 0;
  };
  std::optional<std::future<Answer>> m_pending;
  std::vector<gran::DiskContact> m_contacts;
  int m_bedDisks = 0;
  std::int64_t m_contactsStep = -1;
};

}  // namespace ui
