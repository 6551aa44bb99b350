#pragma once
/// @file OptionText.h
/// How every command line (the subcommands and the window's) shows a refused
/// option, and the usage errors they all refuse alike.

#include <QCommandLineParser>
#include <QString>

#include <string>

namespace sa::io {

/// A value as a message shows it: as typed, or JSON-quoted when it is empty, has
/// surrounding space or holds control characters (so " bullet" cannot read as bullet).
std::string shownValue(const QString& value);

/// A key of a JSON file as a message shows it: as written when it is a plain short
/// name, else quoted with escapes and cut at 40 characters ("..."), so a message stays
/// one short line whatever the file holds.
std::string shownKey(const QString& key);

/// "OPTION = VALUE: RULE", the form of every refused option.
QString optionError(const QString& option, const QString& value, const QString& rule);

/// The first usage error of a parsed command line, or an empty string: an option
/// given twice (which one counts would be a guess; except the `repeatable` ones, whose
/// every value counts) or an option with an empty value.
QString repeatedOrEmptyOption(const QCommandLineParser& p, const QStringList& repeatable = {});

/// The refusal of the first argument in argv[1..argc) that is not valid UTF-8, or an
/// empty string. Qt turns such bytes into U+FFFD, so "r\xfe" and "r\xff" would name
/// one folder and an existing "bad\xff.json" none: such names are refused instead.
std::string nonUtf8Argument(int argc, const char* const* argv);

}  // namespace sa::io
