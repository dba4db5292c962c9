#pragma once
/// @file
/// The log dock: PathLab's log facade (with OMPL's messages forwarded into it) shown in a text pane. Messages
/// come from any thread (planners log from theirs) and are queued to the GUI thread.

#include <QtCore/QObject>
#include <QtWidgets/QWidget>

#include "pathlab/core/Log.h"

QT_FORWARD_DECLARE_CLASS(QPlainTextEdit)

namespace pathlab::gui
{

/// Receives core's log messages on any thread and re-emits them on the GUI thread. One per process, never
/// destroyed (a planner thread may still log while the application exits).
class LogBridge : public QObject
{
    Q_OBJECT
public:
    /// Installs the sink (and OMPL's forwarding) on first use.
    static LogBridge &instance();

signals:
    void messageLogged(int level, const QString &message);

private:
    LogBridge() = default;
};

class LogPanel : public QWidget
{
    Q_OBJECT
public:
    explicit LogPanel(QWidget *parent = nullptr);
    /// Appends a line (also used by the app itself for its own messages).
    void append(core::LogLevel level, const QString &message);
    QString text() const;

private:
    QPlainTextEdit *view_ = nullptr;
};

}  // namespace pathlab::gui
