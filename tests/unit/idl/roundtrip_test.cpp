// A generated type survives serialize → deserialize through its Fast DDS type support.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "gnc_common.h"
#include "gnc_commonPubSubTypes.h"

TEST(IdlRoundTrip, HeaderSurvivesCdr) {
  gnc::Header in;
  in.source("gnc-ephemeris");
  in.seq(123456789012345ULL);
  gnc::SimTime stamp;
  stamp.t_s(5580.125);
  stamp.tick(55801);
  in.stamp(stamp);

  gnc::HeaderPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&in)());
  ASSERT_TRUE(type.serialize(&in, &payload));
  gnc::Header out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.source(), "gnc-ephemeris");
  EXPECT_EQ(out.seq(), in.seq());
  EXPECT_EQ(out.stamp().t_s(), 5580.125);
  EXPECT_EQ(out.stamp().tick(), 55801u);
  EXPECT_TRUE(out == in);
}

TEST(IdlRoundTrip, QuaternionAndVectorSurviveCdr) {
  gnc::Quaternion q;
  q.w(0.5);
  q.x(-0.5);
  q.y(0.5);
  q.z(-0.5);
  gnc::QuaternionPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&q)());
  ASSERT_TRUE(type.serialize(&q, &payload));
  gnc::Quaternion back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_TRUE(back == q);

  gnc::Vector3 v;
  v.x(1e-300);
  v.y(-7.5e6);
  v.z(3.0);
  gnc::Vector3PubSubType vtype;
  eprosima::fastrtps::rtps::SerializedPayload_t vpayload(vtype.getSerializedSizeProvider(&v)());
  ASSERT_TRUE(vtype.serialize(&v, &vpayload));
  gnc::Vector3 vback;
  ASSERT_TRUE(vtype.deserialize(&vpayload, &vback));
  EXPECT_TRUE(vback == v);
}
