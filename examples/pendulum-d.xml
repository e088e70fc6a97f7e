<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000013" rootId="1000129" dataRevision="87406933-4852-4a5e-8f72-f8374e5cee1c">
 <object type="SimulatedPendulum" name="pendulum" id="1000130">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">350</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="SimulatedPendulum">
   <double name="gravity">9.81</double>
   <double name="bladeMass">0.1</double>
   <double name="centreOfMassDistance">0.1</double>
   <double name="inertia">0.003</double>
   <double name="motorTorque">0.6</double>
   <double name="motorTimeConstant">0.01</double>
   <double name="viscousFriction">0.1</double>
   <double name="coulombFriction">0.003</double>
   <int name="updatesPerStep">50</int>
   <bool name="simulateLatency">false</bool>
   <double name="latencyMinimumSeconds">0.02</double>
   <double name="latencyMaximumSeconds">0.08</double>
   <bool name="simulateReadoutJitter">false</bool>
   <double name="readoutJitterSeconds">0.005</double>
   <bool name="simulateAngleResolution">false</bool>
   <double name="angleResolutionDegrees">0.07</double>
   <int64 name="noiseSeed">1</int64>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000131">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">populationCode</enum>
    <double name="decay">8</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000132">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">9</int>
    <bool name="circular">false</bool>
    <enum name="encoding">populationCode</enum>
    <double name="decay">4</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000133">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.0833333333333333</double>
    <double name="maximum">1.0833333333333333</double>
    <int name="states">13</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000134">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">populationCode</enum>
    <double name="decay">3.5</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="graph" id="1000135">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000136">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000131"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000137">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000134"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000138">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">9</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000132"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000139">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">13</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000133"/>
   </section>
  </object>
  <object type="FactorNode" name="P(A,A+1,S,M)" id="1000141">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">4</int>
    <reference name="variable0" id="1000136"/>
    <reference name="variable1" id="1000137"/>
    <reference name="variable2" id="1000138"/>
    <reference name="variable3" id="1000139"/>
    <ints name="shape">12 12 9 13</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="trainer" id="1000140">
  <section class="GraphTrainer">
   <reference name="graph" id="1000135"/>
   <reference name="dataModel" id="1000130"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="CountingTrainer" name="counting" id="1000142">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000141"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="CountingTrainer">
    <double name="pseudoCount">0</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="controller" id="1000143">
  <section class="PendulumController">
   <reference name="graph" id="1000135"/>
   <reference name="pendulum" id="1000130"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">0</double>
   <bool name="defaultTowardsTarget">false</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">0</double>
  </section>
 </object>
 <object type="PidController" name="PID" id="1000144">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="evaluation" id="1000145">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-d" id="1000146">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000130"/>
   <reference name="graph" id="1000135"/>
   <reference name="trainer" id="1000140"/>
   <reference name="controller" id="1000143"/>
   <reference name="pid" id="1000144"/>
   <reference name="evaluation" id="1000145"/>
   <string name="experimentType">single-factor-population-code-cpd</string>
   <string name="description">as (c), the factor normalised in output direction (CPD, Fig. 3.5)</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">1</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable">M</string>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
