#include "tools/dbc/dbc_keywords.h"

#include <algorithm>
#include <iterator>

namespace flipnet::tools {

bool is_dbc_keyword(const std::string& word) {
  // Vector's DBC grammar (the NS_ list CANdb++ writes, plus the statements themselves).
  static const char* const kKeywords[] = {
      "BA_",
      "BA_DEF_",
      "BA_DEF_DEF_",
      "BA_DEF_DEF_REL_",
      "BA_DEF_REL_",
      "BA_DEF_SGTYPE_",
      "BA_REL_",
      "BA_SGTYPE_",
      "BO_",
      "BO_TX_BU_",
      "BS_",
      "BU_",
      "BU_BO_REL_",
      "BU_EV_REL_",
      "BU_SG_REL_",
      "CAT_",
      "CAT_DEF_",
      "CM_",
      "ENVVAR_DATA_",
      "EV_",
      "EV_DATA_",
      "FILTER",
      "NS_",
      "NS_DESC_",
      "SGTYPE_",
      "SGTYPE_VAL_",
      "SG_",
      "SG_MUL_VAL_",
      "SIGTYPE_VALTYPE_",
      "SIG_GROUP_",
      "SIG_TYPE_REF_",
      "SIG_VALTYPE_",
      "VAL_",
      "VAL_TABLE_",
      "VERSION",
  };
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&word](const char* keyword) { return word == keyword; });
}

}  // namespace flipnet::tools
