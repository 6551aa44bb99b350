#pragma once
// A CSV file the program wrote, as rows of cells by column name (no quoted commas in the
// cells read by the tests that use it).
#include <QString>
#include <QStringList>

#include <vector>

#include "RunProgram.h"

struct CsvTable {
    QStringList header;
    std::vector<QStringList> rows;
    /// The cell of `column` in data row `row`; empty when the column or the cell is missing,
    /// so that a comparison with an expected value fails rather than reads out of bounds.
    [[nodiscard]] QString cell(std::size_t row, const QString& column) const {
        return rows.at(row).value(header.indexOf(column));
    }
};

inline CsvTable readCsvTable(const QString& path) {
    CsvTable t;
    const QList<QByteArray> lines = readAll(path).trimmed().split('\n');
    t.header = QString::fromUtf8(lines.front()).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i)
        t.rows.push_back(QString::fromUtf8(lines[i]).split(','));
    return t;
}
