<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PTJoint" guid="{bf255d8d-88f4-9d75-4359-05ce62bf4818}" description="Lumped joint with third-order Poynting-Thomson muscle-tendon dynamics (inertia M driven through a tendon K_S in series with a muscle K_P parallel C_P; Piovesan, Pierobon &amp; Mussa-Ivaldi 2012, Fig. 1B)" author="armstiff contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="armstiff fmu_build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PTJoint" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls of the FMI functions (state changes, steps)"/>
    <Category name="logStatusWarning" description="Messages with status warning"/>
    <Category name="logStatusDiscard" description="Messages with status discard (a step that could not be taken)"/>
    <Category name="logStatusError" description="Messages with status error (rejected calls and values)"/>
    <Category name="logStatusFatal" description="Messages with status fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent">
      <Real unit="s"/></ScalarVariable>
    <ScalarVariable name="M" valueReference="1" description="Joint inertia M (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.002" unit="kg.m2" min="0.0"/></ScalarVariable>
    <ScalarVariable name="K_S" valueReference="2" description="Tendon (series) stiffness K^S (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="50.1" unit="N.m/rad" min="0.0"/></ScalarVariable>
    <ScalarVariable name="K_P" valueReference="3" description="Muscle (parallel) stiffness K^P (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="18.9" unit="N.m/rad" min="0.0"/></ScalarVariable>
    <ScalarVariable name="C_P" valueReference="4" description="Muscle (parallel) damping C^P (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.37" unit="N.m.s/rad" min="0.0"/></ScalarVariable>
    <ScalarVariable name="h_max" valueReference="5" description="Longest internal sub-step (&gt;= 1e-9 s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001" unit="s" min="1e-9"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="6" description="Start joint angle x(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="v0" valueReference="7" description="Start joint angular velocity v(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="z0" valueReference="8" description="Start muscle-tendon interface position z(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad"/></ScalarVariable>
    <ScalarVariable name="tau_ext" valueReference="9" description="External torque on the joint" causality="input">
      <Real start="0.0" unit="N.m"/></ScalarVariable>
    <ScalarVariable name="F_a" valueReference="10" description="Active muscle torque in the K^P-C^P branch" causality="input">
      <Real start="0.0" unit="N.m"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="11" description="Joint angle" causality="output">
      <Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="12" description="Joint angular velocity" causality="output">
      <Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="z" valueReference="13" description="Muscle-tendon interface position" causality="output">
      <Real unit="rad"/></ScalarVariable>
    <ScalarVariable name="sigma" valueReference="14" description="Tendon torque K^S (x - z)" causality="output">
      <Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="kappa" valueReference="15" description="Stiffness ratio K^S/K^P (K^S = kappa K^P)" causality="output" variability="discrete">
      <Real/></ScalarVariable>
    <ScalarVariable name="c_crit_low" valueReference="16" description="Lower critical damping (0 when kappa &lt; 8: no interval)" causality="output" variability="discrete">
      <Real unit="N.m.s/rad"/></ScalarVariable>
    <ScalarVariable name="c_crit_high" valueReference="17" description="Upper critical damping (0 when kappa &lt; 8: no interval)" causality="output" variability="discrete">
      <Real unit="N.m.s/rad"/></ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="18" description="Damping ratio of the quadratic factor" causality="output" variability="discrete">
      <Real/></ScalarVariable>
    <ScalarVariable name="has_critical_interval" valueReference="19" description="A finite critical-damping interval exists (kappa &gt;= 8)" causality="output" variability="discrete">
      <Boolean/></ScalarVariable>
    <ScalarVariable name="oscillatory" valueReference="20" description="The free response oscillates (discriminant &gt; 0)" causality="output" variability="discrete">
      <Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
