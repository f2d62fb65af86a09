<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participants as clients of a discovery server, for networks without
  multicast (lab WiFi). Start the server on a reachable host first:
      fastdds discovery -i 0 -l 192.168.1.10 -p 11811
  then give every Fast DDS process this file as its dds-config option
  (or FASTRTPS_DEFAULT_PROFILES_FILE=...). Same effect without a file:
      ROS_DISCOVERY_SERVER=192.168.1.10:11811
  The prefix is the one `fastdds discovery -i 0` uses (server id 0).
  Cyclone DDS cannot use a discovery server: for mixed-vendor trials without
  multicast, use static peers on both sides (fastdds_peers.xml, cyclonedds_peers.xml).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="swarm_discovery_client" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <discoveryProtocol>CLIENT</discoveryProtocol>
          <discoveryServersList>
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator>
                  <udpv4>
                    <address>192.168.1.10</address>
                    <port>11811</port>
                  </udpv4>
                </locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
