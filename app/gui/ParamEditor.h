#pragma once
/// @file
/// A planner's parameter editor, generated from the parameters the planner declares (ompl::base::ParamSet)
/// and their range hints, as OMPL.app does: "lo:step:hi" gives a spin box, "a,b,c" a choice (a check box for
/// "0,1"), no hint a text field.

#include <string>
#include <utility>
#include <vector>

#include <QtWidgets/QWidget>
#include <ompl/base/SpaceInformation.h>

QT_FORWARD_DECLARE_CLASS(QFormLayout)

namespace pathlab::gui
{

/// One declared parameter as the editor shows it.
struct ParamField
{
    std::string name;
    std::string defaultValue;
    std::string range;  ///< OMPL's range suggestion, as declared
};

/// The declared parameters of @p planner allocated for @p si, sorted by name.
/// @throws core::Error for an unknown planner.
std::vector<ParamField> declaredParams(const std::string &planner, const ompl::base::SpaceInformationPtr &si);

class ParamEditor : public QWidget
{
    Q_OBJECT
public:
    explicit ParamEditor(QWidget *parent = nullptr);

    /// Rebuilds the fields for @p planner. @throws core::Error for an unknown planner.
    void setPlanner(const std::string &planner, const ompl::base::SpaceInformationPtr &si);
    const std::string &planner() const
    {
        return planner_;
    }
    /// The parameters whose value differs from the planner's default, as PlanRequest::params takes them.
    std::vector<std::pair<std::string, std::string>> changedValues() const;
    /// Sets fields by name (unknown names are ignored: a planner may have lost a parameter between versions).
    void setValues(const std::vector<std::pair<std::string, std::string>> &values);
    /// Every field back to the planner's default.
    void resetToDefaults();
    int fieldCount() const
    {
        return static_cast<int>(fields_.size());
    }

signals:
    void valuesChanged();

private:
    struct Field
    {
        ParamField param;
        QWidget *editor = nullptr;
    };
    std::string valueOf(const Field &field) const;
    void setValueOf(Field &field, const std::string &value);

    std::string planner_;
    QFormLayout *form_ = nullptr;
    std::vector<Field> fields_;
};

}  // namespace pathlab::gui
