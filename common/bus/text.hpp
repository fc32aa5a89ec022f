#pragma once
// Text from the bus is bytes from a peer: it may be anything. valid_utf8() decides whether a bounded IDL string is
// text at all; printable() turns any bytes into something a terminal or a JSON encoder can show without harm.
#include <string>
#include <string_view>

namespace gnc::bus {

// RFC 3629 UTF-8: no overlong forms, no UTF-16 surrogates, nothing beyond U+10FFFF, no truncated sequence.
bool valid_utf8(std::string_view text);

// Valid UTF-8 with every byte that is not part of a valid sequence, every C0 control character and DEL written as
// the four characters \xNN (hex), so an operator sees what arrived and a terminal never obeys it. Printable text
// comes back unchanged.
std::string printable(std::string_view bytes);

}  // namespace gnc::bus
