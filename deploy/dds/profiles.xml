<?xml version="1.0" encoding="UTF-8" ?>
<!-- iss-gnc DDS QoS (docs/design.md §2). Every topic has a writer profile "w.<topic>" and a reader profile "r.<topic>";
     both sides set reliability, durability and history explicitly (Fast DDS defaults differ between them).
     Keyed topics (ground/ack by command id, thermal/alarm by alarm id, rendezvous by request id, system/health by
     service) also set resourceLimitsQos: Fast DDS's default max_instances is 10 per writer and per reader, so the
     11th command of a session would have its acks refused. Writers are bounded (ack 512, alarm 512, strategy 128)
     above what the services retain: ended commands' acks beyond the newest 128, alarms the tracker pruned (beyond
     256 acknowledged) and strategies beyond the newest 64 are unregistered, which frees their instance once every
     reader has acknowledged it. Readers stay unbounded (0): a reader sees the union of several writers.
     Every profile turns data-sharing delivery OFF (Fast DDS turns it on by itself for bounded unkeyed types between
     processes of one host): in Fast DDS 2.9 a data-sharing writer can only reuse a pool slot once every matched
     reader has released it, and after short-lived gnc-ground processes came and went, the actuator's
     attitude/state writer intermittently found no free slot, so every write failed after the 100-ms blocking time
     and the lockstep clock stalled one 3-s timeout per tick. Delivery goes through the shared-memory transport. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="gnc_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <!-- a dead process is unmatched within ~3 s instead of the 20-s default -->
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- ephemeris/state: every tick, reliable, transient-local (like attitude/command and attitude/state): a restarted
         service receives the last ticks of the stream it joins (its writer's history of 50), so it can answer the tick
         in flight at once -- a restarted actuator sim the tick it is at, a restarted planner the newest tick -- and a
         restarted clock master learns the last tick answered. Every service ignores history older than its state. -->
    <data_writer profile_name="w.ephemeris_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <!-- a sample lost on the way (e.g. a full shared-memory port) is repaired at the next heartbeat: 100 ms, not
           the 3-s default that would stall a lockstep tick for seconds -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.ephemeris_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <!-- attitude/command and attitude/state: control-rate streams, reliable, deadline, liveliness.
         Liveliness of every service writer is MANUAL_BY_TOPIC with a 1-s lease: it is asserted only by the
         service's logic loop (runtime::ServiceRuntime::run asserts each of its writers every 100 ms) and by its
         writes, so a hung or stopped loop is LOST within 1 s -- AUTOMATIC would only prove that the DDS threads are
         alive. Readers request MANUAL_BY_TOPIC too, because Fast DDS 2.9 tracks a matched writer under the
         *reader's* kind, and because its MANUAL_BY_PARTICIPANT tracking is per kind, not per participant: a sample
         from *any* live service's writer renewed every MANUAL_BY_PARTICIPANT writer the reader knew
         (LivelinessManager::assert_liveliness), so a stopped service was reported LOST only when its 3-s
         participant lease ran out (2.8-3.1 s measured), and alone on the bus in 0.8 s. -->
    <data_writer profile_name="w.attitude_command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>2</sec></period></deadline>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
      <!-- a sample lost on the way (e.g. a full shared-memory port) is repaired at the next heartbeat: 100 ms, not
           the 3-s default that would stall a lockstep tick for seconds -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.attitude_command">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>2</sec></period></deadline>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_reader>
    <data_writer profile_name="w.attitude_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>2</sec></period></deadline>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
      <!-- a sample lost on the way (e.g. a full shared-memory port) is repaired at the next heartbeat: 100 ms, not
           the 3-s default that would stall a lockstep tick for seconds -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.attitude_state">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>2</sec></period></deadline>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- thermal/status: every tick, reliable (the lockstep clock waits for it), volatile -->
    <data_writer profile_name="w.thermal_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
      <!-- a sample lost on the way (e.g. a full shared-memory port) is repaired at the next heartbeat: 100 ms, not
           the 3-s default that would stall a lockstep tick for seconds -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.thermal_status">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>50</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- thermal/alarm: on change, transient-local, keyed by alarm id, last states per alarm -->
    <data_writer profile_name="w.thermal_alarm">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>512</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.thermal_alarm">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>4</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <!-- ground/command: on demand, reliable, volatile (a command is not replayed to a restarted service).
         KEEP_ALL on both sides: a KEEP_LAST writer overwrites samples not yet acknowledged, so a reader that
         missed one (a datagram lost on a loaded machine) would never receive it: a command lost in silence. With
         KEEP_ALL a full history makes write() block (then fail, counted and reported), never drop. Lost samples
         are repaired at the next heartbeat: 100 ms, not the 3-s default (acks are due within 2 s). Seen in the
         ground fuzz on a loaded machine with the defaults: the planner received the commands in bursts ~30
         simulated s apart and answered 255 of 2000 while the other services answered all. -->
    <data_writer profile_name="w.ground_command">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos><resourceLimitsQos><max_samples>256</max_samples><max_instances>1</max_instances><max_samples_per_instance>256</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec></max_blocking_time></reliability><durability><kind>VOLATILE</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.ground_command">
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos><resourceLimitsQos><max_samples>256</max_samples><max_instances>1</max_instances><max_samples_per_instance>256</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>

    <!-- ground/ack: keyed by command id, transient-local: a late ground sees every command's recent states.
         thermal/alarm, ground/ack, plan/maneuver: lost samples repaired at a 100-ms heartbeat, as for commands -->
    <data_writer profile_name="w.ground_ack">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>2048</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.ground_ack">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>16</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <!-- plan/maneuver: per plan, transient-local, last 1 -->
    <data_writer profile_name="w.plan_maneuver">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.plan_maneuver">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>

    <!-- system/health: 1 Hz wall, keyed by service, liveliness lease 1 s so a dead service shows within ~1 s -->
    <data_writer profile_name="w.system_health">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="r.system_health">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>1</sec></lease_duration></liveliness>
      </qos>
    </data_reader>
    <!-- rendezvous/request: on demand, reliable, volatile (a request is not replayed to a restarted planner) -->
    <data_writer profile_name="w.rendezvous_request">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>8</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.rendezvous_request">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>8</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>VOLATILE</kind></durability></qos>
    </data_reader>

    <!-- rendezvous/strategy: keyed by request id, transient-local, last 1 per request -->
    <data_writer profile_name="w.rendezvous_strategy">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>128</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="r.rendezvous_strategy">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos><resourceLimitsQos><max_samples>0</max_samples><max_instances>0</max_instances><max_samples_per_instance>1</max_samples_per_instance></resourceLimitsQos></topic>
      <qos><data_sharing><kind>OFF</kind></data_sharing><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
    </data_reader>
  </profiles>
</dds>
