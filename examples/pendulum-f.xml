<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000099" rootId="1000188" dataRevision="5cd6a089-7748-4d3f-a361-19fa725f1484">
 <object type="SimulatedPendulum" name="hidden pendulum" id="1000189">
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
  <object type="DataVariable" name="A" id="1000190">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000191">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">11</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000192">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.05</double>
    <double name="maximum">1.05</double>
    <int name="states">21</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000193">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="hidden graph" id="1000194">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000195">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000190"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000196">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000193"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000197">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000191"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000198">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">21</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000192"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000200">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000201">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000195"/>
    <reference name="variable1" id="1000196"/>
    <reference name="variable2" id="1000200"/>
    <ints name="shape">36 36 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000202">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000200"/>
    <reference name="variable1" id="1000197"/>
    <reference name="variable2" id="1000198"/>
    <ints name="shape">11 11 21</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="hidden trainer" id="1000199">
  <section class="GraphTrainer">
   <reference name="graph" id="1000194"/>
   <reference name="dataModel" id="1000189"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000203">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000201"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000204">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000202"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="hidden controller" id="1000205">
  <section class="PendulumController">
   <reference name="graph" id="1000194"/>
   <reference name="pendulum" id="1000189"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="hidden PID" id="1000206">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="hidden evaluation" id="1000207">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-hidden" id="1000208">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000189"/>
   <reference name="graph" id="1000194"/>
   <reference name="trainer" id="1000199"/>
   <reference name="controller" id="1000205"/>
   <reference name="pid" id="1000206"/>
   <reference name="evaluation" id="1000207"/>
   <string name="experimentType">hidden-variable-em</string>
   <string name="description">Fig. 3.9: F(A,A+1,H) G(H,S,M), A,A+1: 36, M: 21, S: 11, H: 11 states, EM</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="SimulatedPendulum" name="mapping pendulum" id="1000209">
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
  <object type="DataVariable" name="A" id="1000210">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000211">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">11</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000212">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.05</double>
    <double name="maximum">1.05</double>
    <int name="states">21</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000213">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="mapping graph" id="1000214">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000215">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000210"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000216">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000213"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000217">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000211"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000218">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">21</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000212"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000220">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="hA" id="1000221">
   <section class="Node">
    <point name="position" x="-170" y="20"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_A" id="1000222">
   <section class="Node">
    <point name="position" x="-235" y="-50"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000215"/>
    <reference name="variable1" id="1000221"/>
    <ints name="shape">36 12</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hA+1" id="1000223">
   <section class="Node">
    <point name="position" x="-170" y="180"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_A+1" id="1000224">
   <section class="Node">
    <point name="position" x="-235" y="250"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000216"/>
    <reference name="variable1" id="1000223"/>
    <ints name="shape">36 12</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hS" id="1000225">
   <section class="Node">
    <point name="position" x="170" y="20"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_S" id="1000226">
   <section class="Node">
    <point name="position" x="235" y="-50"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000217"/>
    <reference name="variable1" id="1000225"/>
    <ints name="shape">11 6</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hM" id="1000227">
   <section class="Node">
    <point name="position" x="170" y="180"/>
   </section>
   <section class="VariableNode">
    <int name="states">7</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_M" id="1000228">
   <section class="Node">
    <point name="position" x="235" y="250"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000218"/>
    <reference name="variable1" id="1000227"/>
    <ints name="shape">21 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000229">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000221"/>
    <reference name="variable1" id="1000223"/>
    <reference name="variable2" id="1000220"/>
    <ints name="shape">12 12 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000230">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000220"/>
    <reference name="variable1" id="1000225"/>
    <reference name="variable2" id="1000227"/>
    <ints name="shape">11 6 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="mapping trainer" id="1000219">
  <section class="GraphTrainer">
   <reference name="graph" id="1000214"/>
   <reference name="dataModel" id="1000209"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM R_A" id="1000231">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000222"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_A+1" id="1000232">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000224"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_S" id="1000233">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000226"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_M" id="1000234">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000228"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000235">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000229"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000236">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000230"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="mapping controller" id="1000237">
  <section class="PendulumController">
   <reference name="graph" id="1000214"/>
   <reference name="pendulum" id="1000209"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="mapping PID" id="1000238">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="mapping evaluation" id="1000239">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-mapping" id="1000240">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000209"/>
   <reference name="graph" id="1000214"/>
   <reference name="trainer" id="1000219"/>
   <reference name="controller" id="1000237"/>
   <reference name="pid" id="1000238"/>
   <reference name="evaluation" id="1000239"/>
   <string name="experimentType">mapping-nodes-em</string>
   <string name="description">Fig. 3.15: (e) with mapping nodes R_x to coarser hidden variables</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="SimulatedPendulum" name="hidden high gravity pendulum" id="1000241">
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
   <double name="gravity">39.24</double>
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
  <object type="DataVariable" name="A" id="1000242">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000243">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">11</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000244">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.05</double>
    <double name="maximum">1.05</double>
    <int name="states">21</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000245">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="hidden high gravity graph" id="1000246">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000247">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000242"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000248">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000245"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000249">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000243"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000250">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">21</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000244"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000252">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000253">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000247"/>
    <reference name="variable1" id="1000248"/>
    <reference name="variable2" id="1000252"/>
    <ints name="shape">36 36 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000254">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000252"/>
    <reference name="variable1" id="1000249"/>
    <reference name="variable2" id="1000250"/>
    <ints name="shape">11 11 21</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="hidden high gravity trainer" id="1000251">
  <section class="GraphTrainer">
   <reference name="graph" id="1000246"/>
   <reference name="dataModel" id="1000241"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000255">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000253"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000256">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000254"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="hidden high gravity controller" id="1000257">
  <section class="PendulumController">
   <reference name="graph" id="1000246"/>
   <reference name="pendulum" id="1000241"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="hidden high gravity PID" id="1000258">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="hidden high gravity evaluation" id="1000259">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-hidden-high-gravity" id="1000260">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000241"/>
   <reference name="graph" id="1000246"/>
   <reference name="trainer" id="1000251"/>
   <reference name="controller" id="1000257"/>
   <reference name="pid" id="1000258"/>
   <reference name="evaluation" id="1000259"/>
   <string name="experimentType">hidden-variable-em</string>
   <string name="description">Fig. 3.9: F(A,A+1,H) G(H,S,M), A,A+1: 36, M: 21, S: 11, H: 11 states, EM</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="SimulatedPendulum" name="mapping high gravity pendulum" id="1000261">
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
   <double name="gravity">39.24</double>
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
  <object type="DataVariable" name="A" id="1000262">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000263">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">11</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000264">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.05</double>
    <double name="maximum">1.05</double>
    <int name="states">21</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000265">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">36</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="mapping high gravity graph" id="1000266">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000267">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000262"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000268">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000265"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000269">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000263"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000270">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">21</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000264"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000272">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="hA" id="1000273">
   <section class="Node">
    <point name="position" x="-170" y="20"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_A" id="1000274">
   <section class="Node">
    <point name="position" x="-235" y="-50"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000267"/>
    <reference name="variable1" id="1000273"/>
    <ints name="shape">36 12</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hA+1" id="1000275">
   <section class="Node">
    <point name="position" x="-170" y="180"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_A+1" id="1000276">
   <section class="Node">
    <point name="position" x="-235" y="250"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000268"/>
    <reference name="variable1" id="1000275"/>
    <ints name="shape">36 12</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hS" id="1000277">
   <section class="Node">
    <point name="position" x="170" y="20"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_S" id="1000278">
   <section class="Node">
    <point name="position" x="235" y="-50"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000269"/>
    <reference name="variable1" id="1000277"/>
    <ints name="shape">11 6</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="VariableNode" name="hM" id="1000279">
   <section class="Node">
    <point name="position" x="170" y="180"/>
   </section>
   <section class="VariableNode">
    <int name="states">7</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="R_M" id="1000280">
   <section class="Node">
    <point name="position" x="235" y="250"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000270"/>
    <reference name="variable1" id="1000279"/>
    <ints name="shape">21 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000281">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000273"/>
    <reference name="variable1" id="1000275"/>
    <reference name="variable2" id="1000272"/>
    <ints name="shape">12 12 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000282">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000272"/>
    <reference name="variable1" id="1000277"/>
    <reference name="variable2" id="1000279"/>
    <ints name="shape">11 6 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="mapping high gravity trainer" id="1000271">
  <section class="GraphTrainer">
   <reference name="graph" id="1000266"/>
   <reference name="dataModel" id="1000261"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM R_A" id="1000283">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000274"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_A+1" id="1000284">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000276"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_S" id="1000285">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000278"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM R_M" id="1000286">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000280"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000287">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000281"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000288">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000282"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="mapping high gravity controller" id="1000289">
  <section class="PendulumController">
   <reference name="graph" id="1000266"/>
   <reference name="pendulum" id="1000261"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="mapping high gravity PID" id="1000290">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="mapping high gravity evaluation" id="1000291">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-mapping-high-gravity" id="1000292">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000261"/>
   <reference name="graph" id="1000266"/>
   <reference name="trainer" id="1000271"/>
   <reference name="controller" id="1000289"/>
   <reference name="pid" id="1000290"/>
   <reference name="evaluation" id="1000291"/>
   <string name="experimentType">mapping-nodes-em</string>
   <string name="description">Fig. 3.15: (e) with mapping nodes R_x to coarser hidden variables</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="SimulatedPendulum" name="coarse pendulum" id="1000293">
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
  <object type="DataVariable" name="A" id="1000294">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000295">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">6</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000296">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.1666666666666667</double>
    <double name="maximum">1.1666666666666667</double>
    <int name="states">7</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000297">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="coarse graph" id="1000298">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000299">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000294"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000300">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000297"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000301">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000295"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000302">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">7</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000296"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000304">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000305">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000299"/>
    <reference name="variable1" id="1000300"/>
    <reference name="variable2" id="1000304"/>
    <ints name="shape">12 12 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000306">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000304"/>
    <reference name="variable1" id="1000301"/>
    <reference name="variable2" id="1000302"/>
    <ints name="shape">11 6 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="coarse trainer" id="1000303">
  <section class="GraphTrainer">
   <reference name="graph" id="1000298"/>
   <reference name="dataModel" id="1000293"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000307">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000305"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000308">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000306"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="coarse controller" id="1000309">
  <section class="PendulumController">
   <reference name="graph" id="1000298"/>
   <reference name="pendulum" id="1000293"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="coarse PID" id="1000310">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="coarse evaluation" id="1000311">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-coarse" id="1000312">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000293"/>
   <reference name="graph" id="1000298"/>
   <reference name="trainer" id="1000303"/>
   <reference name="controller" id="1000309"/>
   <reference name="pid" id="1000310"/>
   <reference name="evaluation" id="1000311"/>
   <string name="experimentType">hidden-variable-em</string>
   <string name="description">(e) with the mapping model's hidden resolutions as observed ones: A, A+1: 12, S: 6, M: 7, H: 11 states</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="SimulatedPendulum" name="coarse high gravity pendulum" id="1000313">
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
   <double name="gravity">39.24</double>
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
  <object type="DataVariable" name="A" id="1000314">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">0</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="S" id="1000315">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-350</double>
    <double name="maximum">350</double>
    <int name="states">6</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000316">
   <section class="DataVariable">
    <string name="quantity">motor</string>
    <int name="timeShift">0</int>
    <double name="minimum">-1.1666666666666667</double>
    <double name="maximum">1.1666666666666667</double>
    <int name="states">7</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">circularMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A+1" id="1000317">
   <section class="DataVariable">
    <string name="quantity">angle</string>
    <int name="timeShift">4</int>
    <double name="minimum">0</double>
    <double name="maximum">360</double>
    <int name="states">12</int>
    <bool name="circular">true</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="coarse high gravity graph" id="1000318">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000319">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000314"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000320">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000317"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000321">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000315"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000322">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">7</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000316"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000324">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F(A,A+1,H)" id="1000325">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000319"/>
    <reference name="variable1" id="1000320"/>
    <reference name="variable2" id="1000324"/>
    <ints name="shape">12 12 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000326">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000324"/>
    <reference name="variable1" id="1000321"/>
    <reference name="variable2" id="1000322"/>
    <ints name="shape">11 6 7</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="coarse high gravity trainer" id="1000323">
  <section class="GraphTrainer">
   <reference name="graph" id="1000318"/>
   <reference name="dataModel" id="1000313"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000327">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000325"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000328">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000326"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="coarse high gravity controller" id="1000329">
  <section class="PendulumController">
   <reference name="graph" id="1000318"/>
   <reference name="pendulum" id="1000313"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">true</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">1e-06</double>
  </section>
 </object>
 <object type="PidController" name="coarse high gravity PID" id="1000330">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="coarse high gravity evaluation" id="1000331">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="pendulum-f-coarse-high-gravity" id="1000332">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000313"/>
   <reference name="graph" id="1000318"/>
   <reference name="trainer" id="1000323"/>
   <reference name="controller" id="1000329"/>
   <reference name="pid" id="1000330"/>
   <reference name="evaluation" id="1000331"/>
   <string name="experimentType">hidden-variable-em</string>
   <string name="description">(e) with the mapping model's hidden resolutions as observed ones: A, A+1: 12, S: 6, M: 7, H: 11 states</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">300</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
