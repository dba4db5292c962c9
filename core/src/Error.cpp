#include "pathlab/core/Error.h"

namespace pathlab::core
{

std::string formatLocation(const std::string &file, int line, int column, const std::string &field,
                           const std::string &what)
{
    std::string out = file;
    if (line > 0)
    {
        out += ':' + std::to_string(line);
        if (column > 0)
            out += ':' + std::to_string(column);
    }
    if (!out.empty())
        out += ": ";
    if (!field.empty())
        out += field + ": ";
    return out + what;
}

}  // namespace pathlab::core
