<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000098" rootId="1000614" dataRevision="f6986c53-51c8-4d25-94a9-725c272b2572">
 <object type="EnergyCodingSimulatedPendulumModel" name="energy-coding-a pendulum" id="1000615">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">302.67</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="EnergyCodingSimulatedPendulumModel">
   <double name="gravityCoefficient">20</double>
   <double name="speedCoefficient">10.1</double>
   <double name="motorCoefficient">10.01</double>
   <double name="speedToAngleCoefficient">20.178</double>
   <double name="timeConstant">0.0003</double>
   <int name="updatesPerStep">25</int>
   <double name="maximumSpeedAtMc1500">100</double>
   <double name="speedBoundary">100</double>
   <double name="speedResponseSeconds">0.011</double>
   <double name="speedSufficientToReachTop">5969.117988586426</double>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000616">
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
  <object type="DataVariable" name="S" id="1000617">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-302.67</double>
    <double name="maximum">302.67</double>
    <int name="states">9</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000618">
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
  <object type="DataVariable" name="A+1" id="1000619">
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
 <object type="FactorGraph" name="energy-coding-a graph" id="1000620">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000621">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000616"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000622">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000619"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000623">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">9</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000617"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000624">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">13</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000618"/>
   </section>
  </object>
  <object type="FactorNode" name="P(A,A+1,S,M)" id="1000626">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">4</int>
    <reference name="variable0" id="1000621"/>
    <reference name="variable1" id="1000622"/>
    <reference name="variable2" id="1000623"/>
    <reference name="variable3" id="1000624"/>
    <ints name="shape">12 12 9 13</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="energy-coding-a trainer" id="1000625">
  <section class="GraphTrainer">
   <reference name="graph" id="1000620"/>
   <reference name="dataModel" id="1000615"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="CountingTrainer" name="counting" id="1000627">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000626"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="CountingTrainer">
    <double name="pseudoCount">0</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="energy-coding-a controller" id="1000628">
  <section class="PendulumController">
   <reference name="graph" id="1000620"/>
   <reference name="pendulum" id="1000615"/>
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
 <object type="PidController" name="energy-coding-a PID" id="1000629">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="energy-coding-a evaluation" id="1000630">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="energy-coding-a" id="1000631">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000615"/>
   <reference name="graph" id="1000620"/>
   <reference name="trainer" id="1000625"/>
   <reference name="controller" id="1000628"/>
   <reference name="pid" id="1000629"/>
   <reference name="evaluation" id="1000630"/>
   <string name="experimentType">single-factor</string>
   <string name="description">Fig. 3.2: one factor P(A,A+1,S,M), single-state inputs, default command 0</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">1</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="EnergyCodingSimulatedPendulumModel" name="energy-coding-b pendulum" id="1000632">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">302.67</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="EnergyCodingSimulatedPendulumModel">
   <double name="gravityCoefficient">20</double>
   <double name="speedCoefficient">10.1</double>
   <double name="motorCoefficient">10.01</double>
   <double name="speedToAngleCoefficient">20.178</double>
   <double name="timeConstant">0.0003</double>
   <int name="updatesPerStep">25</int>
   <double name="maximumSpeedAtMc1500">100</double>
   <double name="speedBoundary">100</double>
   <double name="speedResponseSeconds">0.011</double>
   <double name="speedSufficientToReachTop">5969.117988586426</double>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000633">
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
  <object type="DataVariable" name="S" id="1000634">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-302.67</double>
    <double name="maximum">302.67</double>
    <int name="states">9</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000635">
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
  <object type="DataVariable" name="A+1" id="1000636">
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
 <object type="FactorGraph" name="energy-coding-b graph" id="1000637">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000638">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000633"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000639">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000636"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000640">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">9</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000634"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000641">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">13</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000635"/>
   </section>
  </object>
  <object type="FactorNode" name="P(A,A+1,S,M)" id="1000643">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">4</int>
    <reference name="variable0" id="1000638"/>
    <reference name="variable1" id="1000639"/>
    <reference name="variable2" id="1000640"/>
    <reference name="variable3" id="1000641"/>
    <ints name="shape">12 12 9 13</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="energy-coding-b trainer" id="1000642">
  <section class="GraphTrainer">
   <reference name="graph" id="1000637"/>
   <reference name="dataModel" id="1000632"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="CountingTrainer" name="counting" id="1000644">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000643"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="CountingTrainer">
    <double name="pseudoCount">0</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="energy-coding-b controller" id="1000645">
  <section class="PendulumController">
   <reference name="graph" id="1000637"/>
   <reference name="pendulum" id="1000632"/>
   <string name="angleVariable">A</string>
   <string name="speedVariable">S</string>
   <string name="motorVariable">M</string>
   <string name="futureAngleVariable">A+1</string>
   <string name="futureSpeedVariable"></string>
   <double name="targetSpeed">0</double>
   <double name="defaultMotorCommand">1</double>
   <bool name="defaultTowardsTarget">false</bool>
   <double name="flatTolerance">1e-09</double>
   <double name="minimumEvidenceProbability">0</double>
  </section>
 </object>
 <object type="PidController" name="energy-coding-b PID" id="1000646">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="energy-coding-b evaluation" id="1000647">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="energy-coding-b" id="1000648">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000632"/>
   <reference name="graph" id="1000637"/>
   <reference name="trainer" id="1000642"/>
   <reference name="controller" id="1000645"/>
   <reference name="pid" id="1000646"/>
   <reference name="evaluation" id="1000647"/>
   <string name="experimentType">single-factor</string>
   <string name="description">as (a), with the highest torque as the default command</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">1</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="EnergyCodingSimulatedPendulumModel" name="energy-coding-c pendulum" id="1000649">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">302.67</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="EnergyCodingSimulatedPendulumModel">
   <double name="gravityCoefficient">20</double>
   <double name="speedCoefficient">10.1</double>
   <double name="motorCoefficient">10.01</double>
   <double name="speedToAngleCoefficient">20.178</double>
   <double name="timeConstant">0.0003</double>
   <int name="updatesPerStep">25</int>
   <double name="maximumSpeedAtMc1500">100</double>
   <double name="speedBoundary">100</double>
   <double name="speedResponseSeconds">0.011</double>
   <double name="speedSufficientToReachTop">5969.117988586426</double>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000650">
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
  <object type="DataVariable" name="S" id="1000651">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-302.67</double>
    <double name="maximum">302.67</double>
    <int name="states">9</int>
    <bool name="circular">false</bool>
    <enum name="encoding">populationCode</enum>
    <double name="decay">4</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000652">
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
  <object type="DataVariable" name="A+1" id="1000653">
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
 <object type="FactorGraph" name="energy-coding-c graph" id="1000654">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000655">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000650"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000656">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000653"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000657">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">9</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000651"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000658">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">13</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000652"/>
   </section>
  </object>
  <object type="FactorNode" name="P(A,A+1,S,M)" id="1000660">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">4</int>
    <reference name="variable0" id="1000655"/>
    <reference name="variable1" id="1000656"/>
    <reference name="variable2" id="1000657"/>
    <reference name="variable3" id="1000658"/>
    <ints name="shape">12 12 9 13</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="energy-coding-c trainer" id="1000659">
  <section class="GraphTrainer">
   <reference name="graph" id="1000654"/>
   <reference name="dataModel" id="1000649"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="CountingTrainer" name="counting" id="1000661">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000660"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="CountingTrainer">
    <double name="pseudoCount">0</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="energy-coding-c controller" id="1000662">
  <section class="PendulumController">
   <reference name="graph" id="1000654"/>
   <reference name="pendulum" id="1000649"/>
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
 <object type="PidController" name="energy-coding-c PID" id="1000663">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="energy-coding-c evaluation" id="1000664">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="energy-coding-c" id="1000665">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000649"/>
   <reference name="graph" id="1000654"/>
   <reference name="trainer" id="1000659"/>
   <reference name="controller" id="1000662"/>
   <reference name="pid" id="1000663"/>
   <reference name="evaluation" id="1000664"/>
   <string name="experimentType">single-factor-population-code</string>
   <string name="description">as (a), exponential population codes as inputs (§3.2.7)</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">1</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <object type="EnergyCodingSimulatedPendulumModel" name="energy-coding-d pendulum" id="1000666">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">302.67</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="EnergyCodingSimulatedPendulumModel">
   <double name="gravityCoefficient">20</double>
   <double name="speedCoefficient">10.1</double>
   <double name="motorCoefficient">10.01</double>
   <double name="speedToAngleCoefficient">20.178</double>
   <double name="timeConstant">0.0003</double>
   <int name="updatesPerStep">25</int>
   <double name="maximumSpeedAtMc1500">100</double>
   <double name="speedBoundary">100</double>
   <double name="speedResponseSeconds">0.011</double>
   <double name="speedSufficientToReachTop">5969.117988586426</double>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000667">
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
  <object type="DataVariable" name="S" id="1000668">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-302.67</double>
    <double name="maximum">302.67</double>
    <int name="states">9</int>
    <bool name="circular">false</bool>
    <enum name="encoding">populationCode</enum>
    <double name="decay">4</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000669">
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
  <object type="DataVariable" name="A+1" id="1000670">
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
 <object type="FactorGraph" name="energy-coding-d graph" id="1000671">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000672">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000667"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000673">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">12</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000670"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000674">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">9</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000668"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000675">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">13</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000669"/>
   </section>
  </object>
  <object type="FactorNode" name="P(A,A+1,S,M)" id="1000677">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">4</int>
    <reference name="variable0" id="1000672"/>
    <reference name="variable1" id="1000673"/>
    <reference name="variable2" id="1000674"/>
    <reference name="variable3" id="1000675"/>
    <ints name="shape">12 12 9 13</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="energy-coding-d trainer" id="1000676">
  <section class="GraphTrainer">
   <reference name="graph" id="1000671"/>
   <reference name="dataModel" id="1000666"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="CountingTrainer" name="counting" id="1000678">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000677"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="CountingTrainer">
    <double name="pseudoCount">0</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="energy-coding-d controller" id="1000679">
  <section class="PendulumController">
   <reference name="graph" id="1000671"/>
   <reference name="pendulum" id="1000666"/>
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
 <object type="PidController" name="energy-coding-d PID" id="1000680">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="energy-coding-d evaluation" id="1000681">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="energy-coding-d" id="1000682">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000666"/>
   <reference name="graph" id="1000671"/>
   <reference name="trainer" id="1000676"/>
   <reference name="controller" id="1000679"/>
   <reference name="pid" id="1000680"/>
   <reference name="evaluation" id="1000681"/>
   <string name="experimentType">single-factor-population-code-cpd</string>
   <string name="description">as (c), the factor normalised in output direction (CPD, Fig. 3.5)</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">1</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable">M</string>
  </section>
 </object>
 <object type="EnergyCodingSimulatedPendulumModel" name="energy-coding-e pendulum" id="1000683">
  <section class="DataModel">
   <double name="stepSeconds">0.05</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="PendulumBaseModel">
   <double name="futureShiftSeconds">0.2</double>
   <double name="maximumSpeed">302.67</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
   <int name="timeStepsUsedForTraining">0</int>
   <double name="explorationChangeProbability">0.1</double>
   <int64 name="explorationSeed">7</int64>
   <int name="explorationAngleBins">12</int>
   <int name="explorationSpeedBins">9</int>
   <int name="explorationMotorBins">13</int>
  </section>
  <section class="EnergyCodingSimulatedPendulumModel">
   <double name="gravityCoefficient">20</double>
   <double name="speedCoefficient">10.1</double>
   <double name="motorCoefficient">10.01</double>
   <double name="speedToAngleCoefficient">20.178</double>
   <double name="timeConstant">0.0003</double>
   <int name="updatesPerStep">25</int>
   <double name="maximumSpeedAtMc1500">100</double>
   <double name="speedBoundary">100</double>
   <double name="speedResponseSeconds">0.011</double>
   <double name="speedSufficientToReachTop">5969.117988586426</double>
   <double name="angle">0</double>
   <double name="speed">0</double>
   <double name="motorCommand">0</double>
  </section>
  <object type="DataVariable" name="A" id="1000684">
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
  <object type="DataVariable" name="S" id="1000685">
   <section class="DataVariable">
    <string name="quantity">speed</string>
    <int name="timeShift">0</int>
    <double name="minimum">-302.67</double>
    <double name="maximum">302.67</double>
    <int name="states">11</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="M" id="1000686">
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
  <object type="DataVariable" name="A+1" id="1000687">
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
 <object type="FactorGraph" name="energy-coding-e graph" id="1000688">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="A" id="1000689">
   <section class="Node">
    <point name="position" x="-300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000684"/>
   </section>
  </object>
  <object type="VariableNode" name="A+1" id="1000690">
   <section class="Node">
    <point name="position" x="-300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000687"/>
   </section>
  </object>
  <object type="VariableNode" name="S" id="1000691">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">11</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000685"/>
   </section>
  </object>
  <object type="VariableNode" name="M" id="1000692">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">21</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000686"/>
   </section>
  </object>
  <object type="VariableNode" name="H" id="1000694">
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
  <object type="FactorNode" name="F(A,A+1,H)" id="1000695">
   <section class="Node">
    <point name="position" x="-120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000689"/>
    <reference name="variable1" id="1000690"/>
    <reference name="variable2" id="1000694"/>
    <ints name="shape">36 36 11</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="G(H,S,M)" id="1000696">
   <section class="Node">
    <point name="position" x="120" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000694"/>
    <reference name="variable1" id="1000691"/>
    <reference name="variable2" id="1000692"/>
    <ints name="shape">11 11 21</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="energy-coding-e trainer" id="1000693">
  <section class="GraphTrainer">
   <reference name="graph" id="1000688"/>
   <reference name="dataModel" id="1000683"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F(A,A+1,H)" id="1000697">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000695"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM G(H,S,M)" id="1000698">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000696"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="PendulumController" name="energy-coding-e controller" id="1000699">
  <section class="PendulumController">
   <reference name="graph" id="1000688"/>
   <reference name="pendulum" id="1000683"/>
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
 <object type="PidController" name="energy-coding-e PID" id="1000700">
  <section class="PidController">
   <double name="proportionalGain">0.02</double>
   <double name="integralGain">0.01</double>
   <double name="derivativeGain">0.002</double>
   <double name="stepSeconds">0.05</double>
  </section>
 </object>
 <object type="PendulumEvaluation" name="energy-coding-e evaluation" id="1000701">
  <section class="PendulumEvaluation">
   <int name="targetCount">500</int>
   <double name="intervalSeconds">2.5</double>
   <double name="finalWindowSeconds">1</double>
   <int64 name="targetSeed">2012</int64>
  </section>
 </object>
 <object type="PendulumExperiment" name="energy-coding-e" id="1000702">
  <section class="PendulumExperiment">
   <reference name="pendulum" id="1000683"/>
   <reference name="graph" id="1000688"/>
   <reference name="trainer" id="1000693"/>
   <reference name="controller" id="1000699"/>
   <reference name="pid" id="1000700"/>
   <reference name="evaluation" id="1000701"/>
   <string name="experimentType">hidden-variable-em</string>
   <string name="description">Fig. 3.9: F(A,A+1,H) G(H,S,M), A,A+1: 36, M: 21, S: 11, H: 11 states, EM</string>
   <int name="trainingPoints">10000</int>
   <int name="trainingRounds">80</int>
   <bool name="skipTrainingIfTrained">true</bool>
   <string name="cpdOutputVariable"></string>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
