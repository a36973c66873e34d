// A schedule's status is written and read in one place (schedule::to_string / schedule::parse_status).
#include <mend/schedule/status.hpp>

#include <gtest/gtest.h>

using mend::schedule::Status;

TEST(ScheduleStatus, ReadsBackEveryWordItWritesAndNothingElse) {
  for (Status s : {Status::optimal, Status::feasible, Status::infeasible, Status::none})
    EXPECT_EQ(mend::schedule::parse_status(mend::schedule::to_string(s)), s);
  EXPECT_FALSE(mend::schedule::parse_status("Optimal"));
  EXPECT_FALSE(mend::schedule::parse_status(""));
  EXPECT_EQ(mend::schedule::status_names(), "optimal, feasible, infeasible, none");
}
