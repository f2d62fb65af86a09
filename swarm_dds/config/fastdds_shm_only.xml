<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS over shared memory only, with a deep port queue: for a trial whose
  processes all run on ONE host and all use Fast DDS (ground station + sim
  agents), at high sample rates. Give it to every process as its dds-config
  option or as FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/fastdds_shm_only.xml.
  Without UDP such a participant reaches no Cyclone DDS process and no other
  host. Why (swarm_dds/README.md, "Throughput"): Fast DDS 2.9's default
  transports queue only 512 messages per SHM port and also send same-host
  samples over UDP; this profile recorded 250,000 samples/s from 100
  batching writers with zero loss where the default lost ~1-5 % at 200,000.
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm_deep</transport_id>
      <type>SHM</type>
      <segment_size>8388608</segment_size>
      <port_queue_capacity>8192</port_queue_capacity>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="shm_only" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>shm_deep</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
