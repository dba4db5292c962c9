#include "LogPanel.h"

#include <QtCore/QDateTime>
#include <QtWidgets/QPlainTextEdit>
#include <QtWidgets/QVBoxLayout>

namespace pathlab::gui
{

LogBridge &LogBridge::instance()
{
    static LogBridge *bridge = []
    {
        auto *b = new LogBridge;
        core::setLogLevel(core::LogLevel::Info);
        core::setLogSink(
            [b](core::LogLevel level, const std::string &message)
            {
                const QString text = QString::fromStdString(message);
                QMetaObject::invokeMethod(
                    b, [b, level, text]() { emit b->messageLogged(static_cast<int>(level), text); },
                    Qt::QueuedConnection);
            });
        core::installOmplForwarding();
        return b;
    }();
    return *bridge;
}

LogPanel::LogPanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    view_ = new QPlainTextEdit(this);
    view_->setObjectName(QStringLiteral("logView"));
    view_->setReadOnly(true);
    view_->setMaximumBlockCount(5000);
    view_->setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    view_->setFont(mono);
    layout->addWidget(view_);
    connect(&LogBridge::instance(), &LogBridge::messageLogged, this,
            [this](int level, const QString &message) { append(static_cast<core::LogLevel>(level), message); });
}

void LogPanel::append(core::LogLevel level, const QString &message)
{
    const char *colour = "#444";
    switch (level)
    {
        case core::LogLevel::Debug:
            colour = "#888";
            break;
        case core::LogLevel::Info:
            colour = "#333";
            break;
        case core::LogLevel::Warning:
            colour = "#b26a00";
            break;
        case core::LogLevel::Error:
            colour = "#c62828";
            break;
    }
    view_->appendHtml(QStringLiteral("<span style='color:#888'>%1</span> <span style='color:%2'><b>%3</b> %4</span>")
                          .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), QLatin1String(colour),
                               QLatin1String(core::logLevelName(level)), message.toHtmlEscaped()));
}

QString LogPanel::text() const
{
    return view_->toPlainText();
}

}  // namespace pathlab::gui
