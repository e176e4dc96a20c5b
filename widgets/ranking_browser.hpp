#pragma once
// The ranking of one re-identification query: its image crops per view, then the top-k gallery
// identities, each with a thumbnail framed green (the query's own identity) or red (another),
// its distance, and the distance split per joint drawn on a skeleton (disc area = the joint's
// share of the distance; hover for the numbers).

#include <optional>
#include <vector>

#include <QImage>
#include <QString>
#include <QWidget>

#include "skeleton/skeleton.hpp"

namespace mvreid {

struct RankingBrowserEntry {
  QString identity;
  double distance = 0.0;
  bool right = false;                 // the query's own identity
  QImage thumbnail;                   // a crop of the identity's gallery frame-set
  PerJoint<double> contribution{};    // NaN where the joint was not compared
  PerJoint<double> jointDistance{};
};

struct RankingBrowserQuery {
  QString title;
  std::vector<QImage> crops;  // one per view
  std::vector<RankingBrowserEntry> entries;
};

class RankingBrowser : public QWidget {
  Q_OBJECT
public:
  explicit RankingBrowser(QWidget* parent = nullptr);

  void setQuery(std::optional<RankingBrowserQuery> query);
  const std::optional<RankingBrowserQuery>& query() const { return query_; }
  int entryCount() const { return query_ ? static_cast<int>(query_->entries.size()) : 0; }

  // Widget geometry of entry i's framed thumbnail and of its skeleton (tests, tooltips).
  QRect entryFrame(int i) const;
  QRect skeletonRect(int i) const;
  static QColor rightColor() { return QColor(40, 190, 70); }
  static QColor wrongColor() { return QColor(215, 45, 45); }
  static constexpr int kFrameWidth = 4;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override { return sizeHint(); }

protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

private:
  int cropsWidth() const;
  QString entryTooltip(int i) const;

  std::optional<RankingBrowserQuery> query_;
};

}  // namespace mvreid
