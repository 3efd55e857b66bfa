<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by gangway-fmu beside the FMUs (fmu/src/osp.rs): the plant and the controller, each input fed by the other's output of the same name. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.002</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="plant" source="gangway-plant.fmu" stepSize="0.002">
      <InitialValues>
        <InitialValue variable="scenario"><String value="operation-normal"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="controller" source="gangway-controller.fmu" stepSize="0.002">
      <InitialValues>
        <InitialValue variable="scenario"><String value="operation-normal"/></InitialValue>
        <InitialValue variable="buttons"><Integer value="1"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection><Variable simulator="plant" name="slew_angle_rad"/><Variable simulator="controller" name="slew_angle_rad"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="luff_angle_rad"/><Variable simulator="controller" name="luff_angle_rad"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="telescope_extension_m"/><Variable simulator="controller" name="telescope_extension_m"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="slew_a_pressure_pa"/><Variable simulator="controller" name="slew_a_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="slew_b_pressure_pa"/><Variable simulator="controller" name="slew_b_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="luff_a_pressure_pa"/><Variable simulator="controller" name="luff_a_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="luff_b_pressure_pa"/><Variable simulator="controller" name="luff_b_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="telescope_a_pressure_pa"/><Variable simulator="controller" name="telescope_a_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="telescope_b_pressure_pa"/><Variable simulator="controller" name="telescope_b_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="supply_pressure_pa"/><Variable simulator="controller" name="supply_pressure_pa"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="bumper_force_n"/><Variable simulator="controller" name="bumper_force_n"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_surge_m"/><Variable simulator="controller" name="mru_surge_m"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_sway_m"/><Variable simulator="controller" name="mru_sway_m"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_heave_m"/><Variable simulator="controller" name="mru_heave_m"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_roll_rad"/><Variable simulator="controller" name="mru_roll_rad"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_pitch_rad"/><Variable simulator="controller" name="mru_pitch_rad"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_yaw_rad"/><Variable simulator="controller" name="mru_yaw_rad"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_surge_rate_m_s"/><Variable simulator="controller" name="mru_surge_rate_m_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_sway_rate_m_s"/><Variable simulator="controller" name="mru_sway_rate_m_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_heave_rate_m_s"/><Variable simulator="controller" name="mru_heave_rate_m_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_roll_rate_rad_s"/><Variable simulator="controller" name="mru_roll_rate_rad_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_pitch_rate_rad_s"/><Variable simulator="controller" name="mru_pitch_rate_rad_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="mru_yaw_rate_rad_s"/><Variable simulator="controller" name="mru_yaw_rate_rad_s"/></VariableConnection>
    <VariableConnection><Variable simulator="plant" name="plant_alarm_word"/><Variable simulator="controller" name="plant_alarm_word"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="slew_effort"/><Variable simulator="plant" name="slew_effort"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="slew_brake"/><Variable simulator="plant" name="slew_brake"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="luff_effort"/><Variable simulator="plant" name="luff_effort"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="luff_brake"/><Variable simulator="plant" name="luff_brake"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="telescope_effort"/><Variable simulator="plant" name="telescope_effort"/></VariableConnection>
    <VariableConnection><Variable simulator="controller" name="telescope_brake"/><Variable simulator="plant" name="telescope_brake"/></VariableConnection>
  </Connections>
</OspSystemStructure>
