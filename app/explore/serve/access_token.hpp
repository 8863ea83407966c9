#pragma once
// The browser front-end's access token: 128 random bits from the kernel (getrandom), written as
// 32 hex digits, new at each start unless --token-file keeps one (created 0600, refused when others
// may read it). A request carries it as the `token` query parameter or as `Authorization: Bearer
// TOKEN`; it is compared in constant time, so the reply's timing says nothing about how much of a
// guess was right.

#include <string>
#include <string_view>

namespace vg::app::explore {

// 32 lowercase hex digits from 16 bytes of getrandom(2).
std::string new_token();

// The token kept in `path`: read when the file exists (owner-only permissions, one line of 32 hex
// digits), otherwise a new one written there with mode 0600. Throws UsageError saying what to change.
std::string token_from_file(const std::string& path);

// a == b in time that depends only on the lengths (so a guess of the right length learns nothing).
bool tokens_equal(std::string_view a, std::string_view b);

// The token a request offers: the `token` query parameter of `resource` ("/path?a=b&token=T"),
// else the Bearer token of the Authorization header value; empty when it offers none.
std::string offered_token(std::string_view resource, std::string_view authorization);

// The path of `resource` without its query ("/state.json?token=T" -> "/state.json").
std::string_view resource_path(std::string_view resource);

}  // namespace vg::app::explore
