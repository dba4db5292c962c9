#include "ParamEditor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <QtWidgets/QCheckBox>
#include <QtWidgets/QComboBox>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QFormLayout>
#include <QtWidgets/QLabel>
#include <QtWidgets/QLineEdit>
#include <QtWidgets/QSpinBox>

#include "pathlab/core/PlannerRegistry.h"

namespace pathlab::gui
{

namespace
{

std::vector<std::string> split(const std::string &text, char separator)
{
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, separator))
        parts.push_back(part);
    return parts;
}

bool parseDouble(const std::string &text, double &value)
{
    try
    {
        std::size_t used = 0;
        value = std::stod(text, &used);
        return used == text.size();
    }
    catch (const std::exception &)
    {
        return false;
    }
}

bool isInteger(double v)
{
    return std::abs(v - std::round(v)) < 1e-12;
}

// Shortest text that reads back as the same number, so an unchanged field compares equal to the default.
std::string formatNumber(double v)
{
    std::ostringstream out;
    out.precision(12);
    out << v;
    return out.str();
}

bool sameValue(const std::string &a, const std::string &b)
{
    double x = 0.0, y = 0.0;
    if (parseDouble(a, x) && parseDouble(b, y))
        return x == y || std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(x));  // x == y: inf
    return a == b;
}

}  // namespace

std::vector<ParamField> declaredParams(const std::string &planner, const ompl::base::SpaceInformationPtr &si)
{
    const ompl::base::PlannerPtr p = core::PlannerRegistry::global().allocate(planner, si);
    std::vector<ParamField> out;
    for (const auto &[name, param] : p->params().getParams())
        out.push_back({name, param->getValue(), param->getRangeSuggestion()});
    std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.name < b.name; });
    return out;
}

ParamEditor::ParamEditor(QWidget *parent) : QWidget(parent)
{
    form_ = new QFormLayout(this);
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
}

void ParamEditor::setPlanner(const std::string &planner, const ompl::base::SpaceInformationPtr &si)
{
    std::vector<ParamField> params = declaredParams(planner, si);
    while (form_->rowCount() > 0)
        form_->removeRow(0);
    fields_.clear();
    planner_ = planner;
    if (params.empty())
        form_->addRow(new QLabel(tr("<i>%1 declares no parameters.</i>").arg(QString::fromStdString(planner))));
    for (const ParamField &param : params)
    {
        Field field{param, nullptr};
        const std::vector<std::string> choices = split(param.range, ',');
        const std::vector<std::string> steps = split(param.range, ':');
        double lo = 0.0, step = 0.0, hi = 0.0, current = 0.0;
        // A spin box cannot hold an infinite default (TRRT's cost_threshold): those get a text field.
        const bool numeric = parseDouble(param.defaultValue, current) && std::isfinite(current);
        if (choices.size() >= 2)
        {
            if (choices.size() == 2 && choices[0] == "0" && choices[1] == "1")
            {
                auto *box = new QCheckBox(this);
                connect(box, &QCheckBox::toggled, this, &ParamEditor::valuesChanged);
                field.editor = box;
            }
            else
            {
                auto *combo = new QComboBox(this);
                for (const std::string &c : choices)
                    combo->addItem(QString::fromStdString(c));
                connect(combo, &QComboBox::currentIndexChanged, this, &ParamEditor::valuesChanged);
                field.editor = combo;
            }
        }
        else if (numeric && (steps.size() == 3 || steps.size() == 2) && parseDouble(steps.front(), lo) &&
                 parseDouble(steps.back(), hi) && (steps.size() == 2 || parseDouble(steps[1], step)))
        {
            if (steps.size() == 2)
                step = (hi - lo) / 100.0;
            // As OMPL.app: a hint written with decimal points ("0.:1.:10000.") is a real parameter.
            const bool real =
                param.range.find('.') != std::string::npos || param.defaultValue.find('.') != std::string::npos;
            if (!real && isInteger(lo) && isInteger(hi) && isInteger(step) && step >= 1.0 && isInteger(current) &&
                std::abs(hi) < 2e9 && std::abs(lo) < 2e9 && std::abs(current) < 2e9)
            {
                auto *spin = new QSpinBox(this);
                // A declared default outside the hint (SPARStwo's max_failures) stays reachable.
                spin->setRange(static_cast<int>(std::min(lo, current)), static_cast<int>(std::max(hi, current)));
                spin->setSingleStep(static_cast<int>(step));
                connect(spin, &QSpinBox::valueChanged, this, &ParamEditor::valuesChanged);
                field.editor = spin;
            }
            else
            {
                auto *spin = new QDoubleSpinBox(this);
                const int decimals =
                    step > 0.0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(step))) + 1, 2, 6) : 4;
                spin->setDecimals(decimals);
                // A declared default outside the hint (e.g. a range computed from the space) stays reachable.
                spin->setRange(std::min(lo, current), std::max(hi, current));
                spin->setSingleStep(step > 0.0 ? step : 0.01);
                connect(spin, &QDoubleSpinBox::valueChanged, this, &ParamEditor::valuesChanged);
                field.editor = spin;
            }
        }
        else
        {
            auto *edit = new QLineEdit(this);
            connect(edit, &QLineEdit::textEdited, this, &ParamEditor::valuesChanged);
            field.editor = edit;
        }
        field.editor->setObjectName(QString::fromStdString("param_" + param.name));
        field.editor->setToolTip(
            tr("%1 (default %2%3)")
                .arg(QString::fromStdString(param.name), QString::fromStdString(param.defaultValue),
                     param.range.empty() ? QString() : tr(", range %1").arg(QString::fromStdString(param.range))));
        setValueOf(field, param.defaultValue);
        // A long name (failed_expansion_score_factor) is elided in the middle rather than widening the dock; the
        // tooltip has it in full.
        auto *label = new QLabel(this);
        const QString name = QString::fromStdString(param.name);
        label->setText(
            label->fontMetrics().elidedText(name, Qt::ElideMiddle, 18 * label->fontMetrics().averageCharWidth()));
        label->setToolTip(field.editor->toolTip());
        form_->addRow(label, field.editor);
        fields_.push_back(field);
    }
}

std::string ParamEditor::valueOf(const Field &field) const
{
    if (auto *box = qobject_cast<QCheckBox *>(field.editor))
        return box->isChecked() ? "1" : "0";
    if (auto *combo = qobject_cast<QComboBox *>(field.editor))
        return combo->currentText().toStdString();
    if (auto *spin = qobject_cast<QSpinBox *>(field.editor))
        return std::to_string(spin->value());
    if (auto *spin = qobject_cast<QDoubleSpinBox *>(field.editor))
        return formatNumber(spin->value());
    return qobject_cast<QLineEdit *>(field.editor)->text().toStdString();
}

void ParamEditor::setValueOf(Field &field, const std::string &value)
{
    double v = 0.0;
    const bool numeric = parseDouble(value, v);
    if (auto *box = qobject_cast<QCheckBox *>(field.editor))
        box->setChecked(numeric ? v != 0.0 : value == "true");
    else if (auto *combo = qobject_cast<QComboBox *>(field.editor))
    {
        int index = combo->findText(QString::fromStdString(value));
        if (index < 0 && numeric)
            for (int i = 0; i < combo->count() && index < 0; ++i)
                if (sameValue(combo->itemText(i).toStdString(), value))
                    index = i;
        if (index >= 0)
            combo->setCurrentIndex(index);
    }
    else if (auto *spin = qobject_cast<QSpinBox *>(field.editor))
        spin->setValue(static_cast<int>(std::lround(v)));
    else if (auto *dspin = qobject_cast<QDoubleSpinBox *>(field.editor))
        dspin->setValue(v);
    else
        qobject_cast<QLineEdit *>(field.editor)->setText(QString::fromStdString(value));
}

std::vector<std::pair<std::string, std::string>> ParamEditor::changedValues() const
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const Field &f : fields_)
    {
        const std::string v = valueOf(f);
        if (!sameValue(v, f.param.defaultValue))
            out.emplace_back(f.param.name, v);
    }
    return out;
}

void ParamEditor::setValues(const std::vector<std::pair<std::string, std::string>> &values)
{
    for (const auto &[name, value] : values)
        for (Field &f : fields_)
            if (f.param.name == name)
                setValueOf(f, value);
}

void ParamEditor::resetToDefaults()
{
    for (Field &f : fields_)
        setValueOf(f, f.param.defaultValue);
}

}  // namespace pathlab::gui
