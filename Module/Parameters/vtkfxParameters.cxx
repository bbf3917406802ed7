#include "vtkfxParameters.h"

#include <cerrno>  // strtod range errors
#include <cmath>   // std::isfinite
#include <cstdlib> // std::strtod
#include <sstream> // messages

namespace vtkfx
{
std::string Join(const std::vector<std::string>& items, const char* separator)
{
  std::string out;
  for (const std::string& item : items)
  {
    out += (out.empty() ? "" : separator) + item;
  }
  return out;
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator))
  {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == separator)
  {
    parts.emplace_back();
  }
  return parts;
}

//------------------------------------------------------------------------------
NamedParameters NamedParameters::Parse(const std::string& text, const std::string& option)
{
  NamedParameters result;
  const size_t colon = text.find(':');
  result.Name = text.substr(0, colon);
  if (result.Name.empty())
  {
    throw UsageError(option + ": missing a name before ':' in '" + text + "'");
  }
  if (colon == std::string::npos)
  {
    return result;
  }
  for (const std::string& token : Split(text.substr(colon + 1), ','))
  {
    const size_t equals = token.find('=');
    if (equals == std::string::npos)
    {
      if (result.Parameters.empty() || token.empty())
      {
        throw UsageError(option + " " + result.Name + ": expected key=value, got '" + token + "'");
      }
      result.Parameters.back().second += "," + token; // continues a comma list
      continue;
    }
    const std::string key = token.substr(0, equals);
    if (key.empty())
    {
      throw UsageError(option + " " + result.Name + ": missing a key in '" + token + "'");
    }
    if (result.Has(key))
    {
      throw UsageError(option + " " + result.Name + ": " + key + " is given twice");
    }
    result.Parameters.emplace_back(key, token.substr(equals + 1));
  }
  return result;
}

bool NamedParameters::Has(const std::string& key) const
{
  return this->Find(key) != nullptr;
}

const std::string* NamedParameters::Find(const std::string& key) const
{
  for (const auto& parameter : this->Parameters)
  {
    if (parameter.first == key)
    {
      return &parameter.second;
    }
  }
  return nullptr;
}

void NamedParameters::CheckKeys(
  const std::vector<std::string>& valid, const std::string& option) const
{
  for (const auto& parameter : this->Parameters)
  {
    bool known = false;
    for (const std::string& key : valid)
    {
      known = known || key == parameter.first;
    }
    if (!known)
    {
      throw UsageError(option + ": unknown parameter '" + parameter.first +
        "' (valid: " + (valid.empty() ? std::string("none") : Join(valid)) + ")");
    }
  }
}

//------------------------------------------------------------------------------
double ParseNumber(const std::string& text, const std::string& what, double min, double max)
{
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
  {
    throw UsageError(what + ": '" + text + "' is not a number");
  }
  if (value < min || value > max)
  {
    std::ostringstream why;
    why << what << ": " << text << " is out of range [" << min << ", " << max << "]";
    throw UsageError(why.str());
  }
  return value;
}

int ParseInteger(const std::string& text, const std::string& what, int min, int max)
{
  const double value = ParseNumber(text, what, min, max);
  if (value != static_cast<double>(static_cast<int>(value)))
  {
    throw UsageError(what + ": '" + text + "' is not an integer");
  }
  return static_cast<int>(value);
}

std::array<double, 3> ParseVector3(
  const std::string& text, const std::string& what, double min, double max)
{
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != 3)
  {
    throw UsageError(what + ": expected three numbers X,Y,Z, got '" + text + "'");
  }
  return { ParseNumber(parts[0], what, min, max), ParseNumber(parts[1], what, min, max),
    ParseNumber(parts[2], what, min, max) };
}

std::vector<double> ParseNumbers(
  const std::string& text, const std::string& what, int count, double min, double max)
{
  const std::vector<std::string> parts = Split(text, ',');
  const size_t n = parts.size();
  if (count > 0 && n != static_cast<size_t>(count))
  {
    const bool plane = what.size() >= 5 && what.compare(what.size() - 5, 5, "plane") == 0;
    const std::string expected = count == 3 ? "three numbers X,Y,Z"
      : count == 4 && plane                 ? "four numbers NX,NY,NZ,D"
      : count == 4                          ? "four numbers R,G,B,A"
                                            : std::to_string(count) + " numbers";
    throw UsageError(what + ": expected " + expected + ", got '" + text + "'");
  }
  if (count < 0 && (n == 0 || n % static_cast<size_t>(-count) != 0))
  {
    throw UsageError(what + ": expected groups of " + std::to_string(-count) +
      " numbers separated by commas, got '" + text + "'");
  }
  std::vector<double> numbers;
  numbers.reserve(parts.size());
  for (const std::string& part : parts)
  {
    numbers.push_back(ParseNumber(part, what, min, max));
  }
  return numbers;
}

}
