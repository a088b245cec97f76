// The text flipnet-dbc prints: per message its id, length, frame kind and cycle, then a table of
// its signals with the layout as the DBC writes it, the bits it covers and the scaling, so a user
// sees what the exporter will bind to.
#pragma once

#include <string>

#include "tools/dbc/dbc_model.h"

namespace flipnet::tools {

// Every message and its signals, after a one-line summary of the file.
std::string format_dbc_listing(const DbcDatabase& db);

// One message in detail: the table, then each signal's comment, start value and value
// descriptions.
std::string format_dbc_message(const DbcMessage& message);

// "0x1F0", "0x18FEF100 ext", "0x40140639 pseudo": the id as flipnet-dbc shows it.
std::string format_dbc_id(const DbcMessage& message);

// The shortest decimal text that reads back to the same double ("0.1", "-1638.35", "1e-05").
std::string format_dbc_number(double value);

}  // namespace flipnet::tools
