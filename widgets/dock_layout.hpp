#pragma once
// The docks of the studio's main window and their arrangement: every panel a tab of one column
// beside the views, the frame-set list (and the edit history) below the tabs, with whole tab
// titles; the default proportions once the window has its size (View > Reset layout), and the
// views alone (F11) and back to the docks as they were.

#include <map>

#include <QByteArray>
#include <QObject>
#include <QString>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace mvreid {

class DockLayout : public QObject {
  Q_OBJECT
 public:
  explicit DockLayout(QMainWindow* window);

  // A dock named `key` (objectName "dock_<key>") holding `widget`; placed by arrange().
  QDockWidget* add(const QString& key, const QString& title, QWidget* widget);
  QDockWidget* dock(const QString& key) const;
  const std::map<QString, QDockWidget*>& docks() const { return docks_; }

  // The default arrangement, and its proportions once the window has its size.
  void arrange();
  void applyDefaultProportions();
  // A saved state restored: the proportions are the saved ones.
  void setRestored(bool restored) { proportioned_ = restored; }
  bool proportioned() const { return proportioned_; }

  void setViewsOnly(bool on);
  bool viewsOnly() const { return viewsOnly_; }
  // What the window saves: the docks as they are, or as they were before the views alone.
  QByteArray state() const;
  // Whole tab titles, scrolling when the column is too narrow for all of them.
  void unelideTabs();

 private:
  QMainWindow* window_;
  std::map<QString, QDockWidget*> docks_;
  bool proportioned_ = false;
  bool viewsOnly_ = false;
  QByteArray beforeViewsOnly_;
};

}  // namespace mvreid
