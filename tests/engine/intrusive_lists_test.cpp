// The intrusive lists under the cell list: O(1) push_front and remove through index links, each
// element in at most one list. Checked against std::list as the model of what the lists hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <list>
#include <vector>

#include "engine/assert.hpp"
#include "engine/rng.hpp"
#include "internal/intrusive_lists.hpp"

namespace {

std::vector<std::uint32_t> contents(const vg::IntrusiveLists& l, std::uint32_t list) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t id = l.head(list); id != l.end(); id = l.next(id)) out.push_back(id);
    return out;
}

}  // namespace

TEST(IntrusiveLists, PushFrontPutsTheElementAtTheHeadOfItsList) {
    vg::IntrusiveLists l;
    l.reset(3, 5);
    l.push_front(0, 1);
    l.push_front(4, 1);
    l.push_front(2, 1);
    l.push_front(3, 2);
    EXPECT_EQ(contents(l, 1), (std::vector<std::uint32_t>{2, 4, 0}));
    EXPECT_EQ(contents(l, 2), (std::vector<std::uint32_t>{3}));
    EXPECT_TRUE(contents(l, 0).empty());
    EXPECT_EQ(l.head(0), l.end());
}

TEST(IntrusiveLists, RemoveTakesAnElementOutOfWhicheverListHoldsItAndKeepsTheOthersInOrder) {
    // Random moves between lists (a disk crossing cells), compared after every step with a model.
    const std::uint32_t lists = 7, n = 40;
    vg::IntrusiveLists l;
    l.reset(lists, n);
    std::vector<std::list<std::uint32_t>> model(lists);
    std::vector<std::uint32_t> where(n);
    vg::Rng rng(11);
    for (std::uint32_t id = 0; id < n; ++id) {
        where[id] = static_cast<std::uint32_t>(rng.next_u64() % lists);
        l.push_front(id, where[id]);
        model[where[id]].push_front(id);
    }
    for (int step = 0; step < 5000; ++step) {
        const auto id = static_cast<std::uint32_t>(rng.next_u64() % n);
        ASSERT_TRUE(l.linked(id));
        l.remove(id);
        model[where[id]].remove(id);
        where[id] = static_cast<std::uint32_t>(rng.next_u64() % lists);
        l.push_front(id, where[id]);
        model[where[id]].push_front(id);
        for (std::uint32_t k = 0; k < lists; ++k)
            ASSERT_EQ(contents(l, k), std::vector<std::uint32_t>(model[k].begin(), model[k].end()))
                << "list " << k << " after step " << step;
    }
}

TEST(IntrusiveLists, RemovingTheOnlyOrLastElementLeavesTheListConsistent) {
    vg::IntrusiveLists l;
    l.reset(2, 3);
    l.push_front(1, 0);
    l.remove(1);
    EXPECT_EQ(l.head(0), l.end());
    l.push_front(0, 0);
    l.push_front(2, 0);
    l.remove(0);  // the last element: its successor is the sentinel
    EXPECT_EQ(contents(l, 0), (std::vector<std::uint32_t>{2}));
    l.push_front(1, 0);
    EXPECT_EQ(contents(l, 0), (std::vector<std::uint32_t>{1, 2}));
}

TEST(IntrusiveLists, ClearEmptiesEveryListAndElementsCanBeInsertedAgain) {
    vg::IntrusiveLists l;
    l.reset(4, 8);
    for (std::uint32_t id = 0; id < 8; ++id) l.push_front(id, id % 4);
    l.clear();
    for (std::uint32_t k = 0; k < 4; ++k) EXPECT_TRUE(contents(l, k).empty());
    for (std::uint32_t id = 0; id < 8; ++id) l.push_front(id, 3 - id % 4);
    EXPECT_EQ(contents(l, 3), (std::vector<std::uint32_t>{4, 0}));
    EXPECT_EQ(contents(l, 0), (std::vector<std::uint32_t>{7, 3}));
}

TEST(IntrusiveListsDeathTest, RemovingAnElementThatIsInNoListBreaksAContractWhereContractsAreOn) {
    if (!VG_ASSERTS_ON) GTEST_SKIP() << "VG_ASSERT is compiled out of this build (NDEBUG)";
    vg::IntrusiveLists l;
    l.reset(2, 3);
    l.push_front(0, 0);
    EXPECT_DEATH(l.remove(1), "engine contract broken");
}
