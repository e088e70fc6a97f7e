<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000304" rootId="1000412" dataRevision="0c5ac81e-359b-44c2-a4d3-1bb8d3081a2f">
 <object type="SimulatedKatana" name="arm" id="1000413">
  <section class="DataModel">
   <double name="stepSeconds">0.04</double>
   <int name="recordedSteps">0</int>
  </section>
  <section class="KatanaBaseModel">
   <double name="tableMargin">30</double>
   <double name="baseColumnRadius">90</double>
   <double name="selfClearance">60</double>
   <bool name="recording">false</bool>
   <int name="recordedTimesteps">0</int>
  </section>
  <section class="SimulatedKatana">
   <double name="speedFraction">1</double>
   <bool name="simulateEncoderResolution">true</bool>
   <double name="angle1">3.0743769999999997</double>
   <double name="angle2">1.016672</double>
   <double name="angle3">3.0578024999999998</double>
   <double name="angle4">3.063005</double>
  </section>
  <object type="DataVariable" name="X" id="1000414">
   <section class="DataVariable">
    <string name="quantity">x</string>
    <int name="timeShift">0</int>
    <double name="minimum">-631.8</double>
    <double name="maximum">631.8</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="Y" id="1000415">
   <section class="DataVariable">
    <string name="quantity">y</string>
    <int name="timeShift">0</int>
    <double name="minimum">-631.8</double>
    <double name="maximum">631.8</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="Z" id="1000416">
   <section class="DataVariable">
    <string name="quantity">z</string>
    <int name="timeShift">0</int>
    <double name="minimum">-171.5</double>
    <double name="maximum">631.8</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A1" id="1000417">
   <section class="DataVariable">
    <string name="quantity">a1</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.116064</double>
    <double name="maximum">6.03269</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A2" id="1000418">
   <section class="DataVariable">
    <string name="quantity">a2</string>
    <int name="timeShift">0</int>
    <double name="minimum">-0.135228</double>
    <double name="maximum">2.168572</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A3" id="1000419">
   <section class="DataVariable">
    <string name="quantity">a3</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.919789</double>
    <double name="maximum">5.195816</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A4" id="1000420">
   <section class="DataVariable">
    <string name="quantity">a4</string>
    <int name="timeShift">0</int>
    <double name="minimum">1.108284</double>
    <double name="maximum">5.017726</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="katana-ik-200k graph" id="1000421">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000422">
   <section class="Node">
    <point name="position" x="-300" y="-80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000414"/>
   </section>
  </object>
  <object type="VariableNode" name="Y" id="1000423">
   <section class="Node">
    <point name="position" x="-300" y="80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000415"/>
   </section>
  </object>
  <object type="VariableNode" name="Z" id="1000424">
   <section class="Node">
    <point name="position" x="-100" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000416"/>
   </section>
  </object>
  <object type="VariableNode" name="A1" id="1000425">
   <section class="Node">
    <point name="position" x="300" y="-160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000417"/>
   </section>
  </object>
  <object type="VariableNode" name="A2" id="1000426">
   <section class="Node">
    <point name="position" x="300" y="-60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000418"/>
   </section>
  </object>
  <object type="VariableNode" name="A3" id="1000427">
   <section class="Node">
    <point name="position" x="300" y="60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000419"/>
   </section>
  </object>
  <object type="VariableNode" name="A4" id="1000428">
   <section class="Node">
    <point name="position" x="300" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000420"/>
   </section>
  </object>
  <object type="VariableNode" name="H1" id="1000429">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">60</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000430">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">40</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000432">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000422"/>
    <reference name="variable1" id="1000423"/>
    <reference name="variable2" id="1000429"/>
    <ints name="shape">10 10 60</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000434">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000429"/>
    <reference name="variable1" id="1000425"/>
    <reference name="variable2" id="1000430"/>
    <ints name="shape">60 10 40</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000436">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000430"/>
    <reference name="variable1" id="1000424"/>
    <reference name="variable2" id="1000426"/>
    <ints name="shape">40 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000438">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000430"/>
    <reference name="variable1" id="1000427"/>
    <reference name="variable2" id="1000428"/>
    <ints name="shape">40 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-ik-200k trainer" id="1000431">
  <section class="GraphTrainer">
   <reference name="graph" id="1000421"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000433">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000432"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000435">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000434"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000437">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000436"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000439">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000438"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-ik-200k controller" id="1000440">
  <section class="KatanaController">
   <reference name="graph" id="1000421"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-ik-200k evaluation" id="1000441">
  <section class="KatanaEvaluation">
   <int name="targetCount">200</int>
   <int64 name="targetSeed">1</int64>
   <double name="moveSeconds">0.3</double>
   <double name="secondsPerTarget">10</double>
   <double name="toleranceMillimetres">5</double>
   <double name="progressMillimetres">1</double>
   <int name="patienceDecisions">5</int>
   <bool name="fixedInterval">true</bool>
  </section>
 </object>
 <object type="KatanaExperiment" name="katana-ik-200k" id="1000442">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000421"/>
   <reference name="trainer" id="1000431"/>
   <reference name="controller" id="1000440"/>
   <reference name="evaluation" id="1000441"/>
   <string name="description">Fig. 3.20: X, Y, Z, A1-A4 at 10 states, H1 60, H2 40, 200,000 points of reaching movements, 2000 EM rounds</string>
   <int name="trainingPoints">200000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
