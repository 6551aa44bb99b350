#include "runs/RunsTable.h"

#include <QBrush>
#include <QPixmap>

#include "params/Number.h"
#include "runs/RunList.h"

namespace sa::ui {

namespace {

struct ColumnText {
    const char* header;  // in the window
    const char* key;     // in the CSV
    const char* tip;
};

constexpr ColumnText kColumns[RunsTable::ColumnCount] = {
    {"Run", "run", "What differs from the loaded scenario"},
    {"Shown", "shown", "Drawn in the charts and the arm view"},
    {"t [s]", "t", "The run's sim time"},
    {"RMS e₁", "rmsError1", "RMS tracking error of joint 1 since reset, rad (Table I)"},
    {"RMS e₂", "rmsError2", "RMS tracking error of joint 2 since reset, rad (Table I)"},
    {"max |e₁| late", "maxErrorAfter1", "max |e| of joint 1 after the settle window, rad"},
    {"max |e₂| late", "maxErrorAfter2", "max |e| of joint 2 after the settle window, rad"},
    {"chattering₁", "chattering1", "Total variation of Γ₁ per second, N·m/s"},
    {"chattering₂", "chattering2", "Total variation of Γ₂ per second, N·m/s"},
    {"max |Γ₁|", "maxTorque1", "N·m"},
    {"max |Γ₂|", "maxTorque2", "N·m"},
    {"∫Γ₁² dt", "torqueEnergy1", "N²·m²·s"},
    {"∫Γ₂² dt", "torqueEnergy2", "N²·m²·s"},
};

QString statusWord(const RunView& r) {
    if (r.status == RunStatus::Diverged) return QStringLiteral("diverged");
    if (r.status == RunStatus::Finished) return QStringLiteral("finished");
    if (r.held) return QStringLiteral("waiting to run");
    return r.lagging ? QStringLiteral("catching up") : QStringLiteral("running");
}

}  // namespace

RunsTable::RunsTable(const RunList& runs, QObject* parent)
    : QAbstractTableModel(parent), runs_(runs) {}

void RunsTable::refresh(bool structure) {
    if (structure) {
        beginResetModel();
        endResetModel();
    } else if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
}

int RunsTable::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(runs_.size());
}

int RunsTable::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

int RunsTable::idAt(int row) const {
    return row >= 0 && row < rowCount() ? runs_.runs()[std::size_t(row)].id : 0;
}

std::optional<double> RunsTable::value(int row, Column c) const {
    const RunView& r = runs_.runs().at(std::size_t(row));
    const JointMetrics& m = r.metrics[c >= Rms1 ? std::size_t(c - Rms1) % 2 : 0];
    switch (c) {
        case Time:
            return r.time;
        case Rms1:
        case Rms2:
            return m.rmsError;
        case Late1:
        case Late2:
            return m.maxErrorAfter;
        case Chatter1:
        case Chatter2:
            return m.chattering;
        case MaxTau1:
        case MaxTau2:
            return m.maxTorque;
        case Energy1:
        case Energy2:
            return m.torqueEnergy;
        default:
            return std::nullopt;
    }
}

QVariant RunsTable::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const RunView& r = runs_.runs()[std::size_t(index.row())];
    const auto c = Column(index.column());
    if (c == Name) {
        if (role == Qt::DisplayRole || role == Qt::UserRole) return r.name;
        if (role == Qt::DecorationRole) {
            QPixmap swatch(14, 14);
            swatch.fill(r.colour);
            return swatch;
        }
        if (role == Qt::ToolTipRole) return r.name + QStringLiteral(" — ") + statusWord(r);
        return {};
    }
    if (c == Shown) {
        if (role == Qt::CheckStateRole) return r.visible ? Qt::Checked : Qt::Unchecked;
        if (role == Qt::UserRole) return r.visible;
        return {};
    }
    const std::optional<double> v = value(index.row(), c);
    if (role == Qt::UserRole) return v ? QVariant(*v) : QVariant(-1.0);
    if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole) return {};
    if (c == Time) {
        const QString t = QString::number(*v, 'f', 3);
        return r.status == RunStatus::Running && !r.lagging ? t : t + " (" + statusWord(r) + ")";
    }
    return v ? QString::number(*v, 'g', 4) : QStringLiteral("n/a");
}

QVariant RunsTable::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || section < 0 || section >= ColumnCount) return {};
    if (role == Qt::DisplayRole) return QString::fromUtf8(kColumns[section].header);
    if (role == Qt::ToolTipRole) return QString::fromUtf8(kColumns[section].tip);
    return {};
}

Qt::ItemFlags RunsTable::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Shown) f |= Qt::ItemIsUserCheckable;
    return f;
}

bool RunsTable::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.column() != Shown || role != Qt::CheckStateRole) return false;
    emit visibilityToggled(idAt(index.row()), value.toInt() == Qt::Checked);
    return true;
}

QByteArray RunsTable::csv(const QList<int>& rows) const {
    std::string out = "run";
    for (int c = Time; c < ColumnCount; ++c) out += std::string(",") + kColumns[c].key;
    out += '\n';
    QList<int> order = rows;
    if (order.isEmpty())
        for (int i = 0; i < rowCount(); ++i) order << i;
    for (int row : order) {
        std::string name = runs_.runs()[std::size_t(row)].name.toStdString();
        // A name holds commas ("nftsmc-t2, k01 = 10"): quoted, as RFC 4180 says.
        std::string quoted = "\"";
        for (char ch : name) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        out += quoted + '"';
        for (int c = Time; c < ColumnCount; ++c) {
            out += ',';
            if (const auto v = value(row, Column(c))) appendNumber(out, *v, NumberForm::Shortest);
        }
        out += '\n';
    }
    return QByteArray::fromStdString(out);
}

QByteArray RunsTable::markdown(const QList<int>& rows) const {
    QString out = "|";
    for (int c = 0; c < ColumnCount; ++c)
        if (c != Shown) out += ' ' + QString::fromUtf8(kColumns[c].header) + " |";
    out += "\n|---|";
    for (int c = Time; c < ColumnCount; ++c) out += "---:|";
    out += '\n';
    QList<int> order = rows;
    if (order.isEmpty())
        for (int i = 0; i < rowCount(); ++i) order << i;
    for (int row : order) {
        QString name = runs_.runs()[std::size_t(row)].name;
        out += "| " + name.replace('|', "\\|") + " |";
        for (int c = Time; c < ColumnCount; ++c) {
            const auto v = value(row, Column(c));
            out += ' ' + (v ? QString::number(*v, 'g', 4) : QStringLiteral("n/a")) + " |";
        }
        out += '\n';
    }
    return out.toUtf8();
}

}  // namespace sa::ui
