#include "widgets/dock_layout.hpp"

#include <algorithm>

#include <QDockWidget>
#include <QMainWindow>
#include <QStringList>
#include <QTabBar>
#include <QTimer>

namespace mvreid {

DockLayout::DockLayout(QMainWindow* window) : QObject(window), window_(window) {
  window_->setTabPosition(Qt::RightDockWidgetArea, QTabWidget::North);
  // Tab bars come and go as docks move: keep their titles whole.
  connect(window_, &QMainWindow::tabifiedDockWidgetActivated, this, &DockLayout::unelideTabs);
}

QDockWidget* DockLayout::add(const QString& key, const QString& title, QWidget* widget) {
  auto* dock = new QDockWidget(title, window_);
  dock->setObjectName("dock_" + key);
  dock->setWidget(widget);
  connect(dock, &QDockWidget::dockLocationChanged, this, [this] { QTimer::singleShot(0, this, &DockLayout::unelideTabs); });
  docks_[key] = dock;
  return dock;
}

QDockWidget* DockLayout::dock(const QString& key) const {
  const auto it = docks_.find(key);
  return it == docks_.end() ? nullptr : it->second;
}

void DockLayout::applyDefaultProportions() {
  // The views get the middle, the panels a column beside them, tabs above the frame-set list.
  proportioned_ = true;
  const int width = window_->width();
  window_->resizeDocks({docks_["fusion"]}, {std::min(width / 2, std::max(460, width * 3 / 10))}, Qt::Horizontal);
  const int h = window_->centralWidget()->height();
  window_->resizeDocks({docks_["fusion"], docks_["browser"]}, {h * 70 / 100, h * 30 / 100}, Qt::Vertical);
}

void DockLayout::arrange() {
  const QStringList tabs{"fusion", "runs", "compare", "matching", "annotation", "scene"};
  for (const auto& [key, dock] : docks_) {
    dock->setFloating(false);
    window_->removeDockWidget(dock);
  }
  window_->addDockWidget(Qt::RightDockWidgetArea, docks_["fusion"]);
  for (int i = 1; i < tabs.size(); ++i) window_->tabifyDockWidget(docks_["fusion"], docks_[tabs[i]]);
  window_->addDockWidget(Qt::RightDockWidgetArea, docks_["browser"], Qt::Vertical);
  window_->tabifyDockWidget(docks_["browser"], docks_["history"]);
  for (const auto& [key, dock] : docks_) dock->show();
  docks_["fusion"]->raise();
  docks_["browser"]->raise();
  unelideTabs();
}

void DockLayout::setViewsOnly(bool on) {
  if (on == viewsOnly_) return;
  viewsOnly_ = on;
  if (on) {
    beforeViewsOnly_ = window_->saveState();
    for (const auto& [key, dock] : docks_) dock->hide();
  } else {
    window_->restoreState(beforeViewsOnly_);
  }
}

QByteArray DockLayout::state() const { return viewsOnly_ ? beforeViewsOnly_ : window_->saveState(); }

void DockLayout::unelideTabs() {
  for (QTabBar* bar : window_->findChildren<QTabBar*>()) {
    if (bar->parent() != window_) continue;  // only the dock areas' own tab bars
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
}

}  // namespace mvreid
