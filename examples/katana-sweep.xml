<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000302" rootId="1000412" dataRevision="a33b07a3-bd84-4d2a-be9b-47e7c5d51658">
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
 <object type="FactorGraph" name="katana-h5-5 graph" id="1000421">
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
    <int name="states">5</int>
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
    <int name="states">5</int>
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
    <ints name="shape">10 10 5</ints>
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
    <ints name="shape">5 10 5</ints>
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
    <ints name="shape">5 10 10</ints>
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
    <ints name="shape">5 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h5-5 trainer" id="1000431">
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
 <object type="KatanaController" name="katana-h5-5 controller" id="1000440">
  <section class="KatanaController">
   <reference name="graph" id="1000421"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h5-5 evaluation" id="1000441">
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
 <object type="KatanaExperiment" name="katana-h5-5" id="1000442">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000421"/>
   <reference name="trainer" id="1000431"/>
   <reference name="controller" id="1000440"/>
   <reference name="evaluation" id="1000441"/>
   <string name="description">hidden sizes H1 5, H2 5; 10 observed states</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-h10-10 graph" id="1000443">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000444">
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
  <object type="VariableNode" name="Y" id="1000445">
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
  <object type="VariableNode" name="Z" id="1000446">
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
  <object type="VariableNode" name="A1" id="1000447">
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
  <object type="VariableNode" name="A2" id="1000448">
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
  <object type="VariableNode" name="A3" id="1000449">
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
  <object type="VariableNode" name="A4" id="1000450">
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
  <object type="VariableNode" name="H1" id="1000451">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000452">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000454">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000444"/>
    <reference name="variable1" id="1000445"/>
    <reference name="variable2" id="1000451"/>
    <ints name="shape">10 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000456">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000451"/>
    <reference name="variable1" id="1000447"/>
    <reference name="variable2" id="1000452"/>
    <ints name="shape">10 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000458">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000452"/>
    <reference name="variable1" id="1000446"/>
    <reference name="variable2" id="1000448"/>
    <ints name="shape">10 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000460">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000452"/>
    <reference name="variable1" id="1000449"/>
    <reference name="variable2" id="1000450"/>
    <ints name="shape">10 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h10-10 trainer" id="1000453">
  <section class="GraphTrainer">
   <reference name="graph" id="1000443"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000455">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000454"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000457">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000456"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000459">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000458"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000461">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000460"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-h10-10 controller" id="1000462">
  <section class="KatanaController">
   <reference name="graph" id="1000443"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h10-10 evaluation" id="1000463">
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
 <object type="KatanaExperiment" name="katana-h10-10" id="1000464">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000443"/>
   <reference name="trainer" id="1000453"/>
   <reference name="controller" id="1000462"/>
   <reference name="evaluation" id="1000463"/>
   <string name="description">hidden sizes H1 10, H2 10; 10 observed states</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-h20-15 graph" id="1000465">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000466">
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
  <object type="VariableNode" name="Y" id="1000467">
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
  <object type="VariableNode" name="Z" id="1000468">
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
  <object type="VariableNode" name="A1" id="1000469">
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
  <object type="VariableNode" name="A2" id="1000470">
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
  <object type="VariableNode" name="A3" id="1000471">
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
  <object type="VariableNode" name="A4" id="1000472">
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
  <object type="VariableNode" name="H1" id="1000473">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000474">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">15</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000476">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000466"/>
    <reference name="variable1" id="1000467"/>
    <reference name="variable2" id="1000473"/>
    <ints name="shape">10 10 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000478">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000473"/>
    <reference name="variable1" id="1000469"/>
    <reference name="variable2" id="1000474"/>
    <ints name="shape">20 10 15</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000480">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000474"/>
    <reference name="variable1" id="1000468"/>
    <reference name="variable2" id="1000470"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000482">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000474"/>
    <reference name="variable1" id="1000471"/>
    <reference name="variable2" id="1000472"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h20-15 trainer" id="1000475">
  <section class="GraphTrainer">
   <reference name="graph" id="1000465"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000477">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000476"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000479">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000478"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000481">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000480"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000483">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000482"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-h20-15 controller" id="1000484">
  <section class="KatanaController">
   <reference name="graph" id="1000465"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h20-15 evaluation" id="1000485">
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
 <object type="KatanaExperiment" name="katana-h20-15" id="1000486">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000465"/>
   <reference name="trainer" id="1000475"/>
   <reference name="controller" id="1000484"/>
   <reference name="evaluation" id="1000485"/>
   <string name="description">hidden sizes H1 20, H2 15; 10 observed states (Fig. 3.22, blue)</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-h30-30 graph" id="1000487">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000488">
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
  <object type="VariableNode" name="Y" id="1000489">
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
  <object type="VariableNode" name="Z" id="1000490">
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
  <object type="VariableNode" name="A1" id="1000491">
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
  <object type="VariableNode" name="A2" id="1000492">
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
  <object type="VariableNode" name="A3" id="1000493">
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
  <object type="VariableNode" name="A4" id="1000494">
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
  <object type="VariableNode" name="H1" id="1000495">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">30</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000496">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">30</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000498">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000488"/>
    <reference name="variable1" id="1000489"/>
    <reference name="variable2" id="1000495"/>
    <ints name="shape">10 10 30</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000500">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000495"/>
    <reference name="variable1" id="1000491"/>
    <reference name="variable2" id="1000496"/>
    <ints name="shape">30 10 30</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000502">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000496"/>
    <reference name="variable1" id="1000490"/>
    <reference name="variable2" id="1000492"/>
    <ints name="shape">30 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000504">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000496"/>
    <reference name="variable1" id="1000493"/>
    <reference name="variable2" id="1000494"/>
    <ints name="shape">30 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h30-30 trainer" id="1000497">
  <section class="GraphTrainer">
   <reference name="graph" id="1000487"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000499">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000498"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000501">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000500"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000503">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000502"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000505">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000504"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-h30-30 controller" id="1000506">
  <section class="KatanaController">
   <reference name="graph" id="1000487"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h30-30 evaluation" id="1000507">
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
 <object type="KatanaExperiment" name="katana-h30-30" id="1000508">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000487"/>
   <reference name="trainer" id="1000497"/>
   <reference name="controller" id="1000506"/>
   <reference name="evaluation" id="1000507"/>
   <string name="description">hidden sizes H1 30, H2 30; 10 observed states</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-h40-30 graph" id="1000509">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000510">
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
  <object type="VariableNode" name="Y" id="1000511">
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
  <object type="VariableNode" name="Z" id="1000512">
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
  <object type="VariableNode" name="A1" id="1000513">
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
  <object type="VariableNode" name="A2" id="1000514">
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
  <object type="VariableNode" name="A3" id="1000515">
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
  <object type="VariableNode" name="A4" id="1000516">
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
  <object type="VariableNode" name="H1" id="1000517">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">40</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000518">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">30</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000520">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000510"/>
    <reference name="variable1" id="1000511"/>
    <reference name="variable2" id="1000517"/>
    <ints name="shape">10 10 40</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000522">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000517"/>
    <reference name="variable1" id="1000513"/>
    <reference name="variable2" id="1000518"/>
    <ints name="shape">40 10 30</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000524">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000518"/>
    <reference name="variable1" id="1000512"/>
    <reference name="variable2" id="1000514"/>
    <ints name="shape">30 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000526">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000518"/>
    <reference name="variable1" id="1000515"/>
    <reference name="variable2" id="1000516"/>
    <ints name="shape">30 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h40-30 trainer" id="1000519">
  <section class="GraphTrainer">
   <reference name="graph" id="1000509"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000521">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000520"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000523">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000522"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000525">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000524"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000527">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000526"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-h40-30 controller" id="1000528">
  <section class="KatanaController">
   <reference name="graph" id="1000509"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h40-30 evaluation" id="1000529">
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
 <object type="KatanaExperiment" name="katana-h40-30" id="1000530">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000509"/>
   <reference name="trainer" id="1000519"/>
   <reference name="controller" id="1000528"/>
   <reference name="evaluation" id="1000529"/>
   <string name="description">hidden sizes H1 40, H2 30; 10 observed states (Fig. 3.22, red)</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-h60-40 graph" id="1000531">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000532">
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
  <object type="VariableNode" name="Y" id="1000533">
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
  <object type="VariableNode" name="Z" id="1000534">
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
  <object type="VariableNode" name="A1" id="1000535">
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
  <object type="VariableNode" name="A2" id="1000536">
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
  <object type="VariableNode" name="A3" id="1000537">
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
  <object type="VariableNode" name="A4" id="1000538">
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
  <object type="VariableNode" name="H1" id="1000539">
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
  <object type="VariableNode" name="H2" id="1000540">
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
  <object type="FactorNode" name="F1" id="1000542">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000532"/>
    <reference name="variable1" id="1000533"/>
    <reference name="variable2" id="1000539"/>
    <ints name="shape">10 10 60</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000544">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000539"/>
    <reference name="variable1" id="1000535"/>
    <reference name="variable2" id="1000540"/>
    <ints name="shape">60 10 40</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000546">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000540"/>
    <reference name="variable1" id="1000534"/>
    <reference name="variable2" id="1000536"/>
    <ints name="shape">40 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000548">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000540"/>
    <reference name="variable1" id="1000537"/>
    <reference name="variable2" id="1000538"/>
    <ints name="shape">40 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-h60-40 trainer" id="1000541">
  <section class="GraphTrainer">
   <reference name="graph" id="1000531"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000543">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000542"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000545">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000544"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000547">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000546"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000549">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000548"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-h60-40 controller" id="1000550">
  <section class="KatanaController">
   <reference name="graph" id="1000531"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-h60-40 evaluation" id="1000551">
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
 <object type="KatanaExperiment" name="katana-h60-40" id="1000552">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000531"/>
   <reference name="trainer" id="1000541"/>
   <reference name="controller" id="1000550"/>
   <reference name="evaluation" id="1000551"/>
   <string name="description">hidden sizes H1 60, H2 40; 10 observed states</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="FactorGraph" name="katana-separated graph" id="1000553">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000554">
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
  <object type="VariableNode" name="Y" id="1000555">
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
  <object type="VariableNode" name="Z" id="1000556">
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
  <object type="VariableNode" name="A1" id="1000557">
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
  <object type="VariableNode" name="A2" id="1000558">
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
  <object type="VariableNode" name="A3" id="1000559">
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
  <object type="VariableNode" name="A4" id="1000560">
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
  <object type="VariableNode" name="H1" id="1000561">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000562">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">15</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000564">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000554"/>
    <reference name="variable1" id="1000555"/>
    <reference name="variable2" id="1000561"/>
    <ints name="shape">10 10 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000566">
   <section class="Node">
    <point name="position" x="-56.666666666666664" y="53.333333333333336"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000561"/>
    <reference name="variable1" id="1000556"/>
    <reference name="variable2" id="1000562"/>
    <ints name="shape">20 10 15</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000568">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="226.66666666666669"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000562"/>
    <reference name="variable1" id="1000557"/>
    <reference name="variable2" id="1000558"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000570">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="313.3333333333333"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000562"/>
    <reference name="variable1" id="1000559"/>
    <reference name="variable2" id="1000560"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-separated trainer" id="1000563">
  <section class="GraphTrainer">
   <reference name="graph" id="1000553"/>
   <reference name="dataModel" id="1000413"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000565">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000564"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000567">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000566"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000569">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000568"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000571">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000570"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-separated controller" id="1000572">
  <section class="KatanaController">
   <reference name="graph" id="1000553"/>
   <reference name="arm" id="1000413"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-separated evaluation" id="1000573">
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
 <object type="KatanaExperiment" name="katana-separated" id="1000574">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000413"/>
   <reference name="graph" id="1000553"/>
   <reference name="trainer" id="1000563"/>
   <reference name="controller" id="1000572"/>
   <reference name="evaluation" id="1000573"/>
   <string name="description">H1 20, H2 15; the Cartesian and the joint side meet only in H2</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="SimulatedKatana" name="arm 20 states" id="1000575">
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
  <object type="DataVariable" name="X" id="1000576">
   <section class="DataVariable">
    <string name="quantity">x</string>
    <int name="timeShift">0</int>
    <double name="minimum">-631.8</double>
    <double name="maximum">631.8</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="Y" id="1000577">
   <section class="DataVariable">
    <string name="quantity">y</string>
    <int name="timeShift">0</int>
    <double name="minimum">-631.8</double>
    <double name="maximum">631.8</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="Z" id="1000578">
   <section class="DataVariable">
    <string name="quantity">z</string>
    <int name="timeShift">0</int>
    <double name="minimum">-171.5</double>
    <double name="maximum">631.8</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A1" id="1000579">
   <section class="DataVariable">
    <string name="quantity">a1</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.116064</double>
    <double name="maximum">6.03269</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A2" id="1000580">
   <section class="DataVariable">
    <string name="quantity">a2</string>
    <int name="timeShift">0</int>
    <double name="minimum">-0.135228</double>
    <double name="maximum">2.168572</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A3" id="1000581">
   <section class="DataVariable">
    <string name="quantity">a3</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.919789</double>
    <double name="maximum">5.195816</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A4" id="1000582">
   <section class="DataVariable">
    <string name="quantity">a4</string>
    <int name="timeShift">0</int>
    <double name="minimum">1.108284</double>
    <double name="maximum">5.017726</double>
    <int name="states">20</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">peakMean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="katana-20-states graph" id="1000583">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000584">
   <section class="Node">
    <point name="position" x="-300" y="-80"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000576"/>
   </section>
  </object>
  <object type="VariableNode" name="Y" id="1000585">
   <section class="Node">
    <point name="position" x="-300" y="80"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000577"/>
   </section>
  </object>
  <object type="VariableNode" name="Z" id="1000586">
   <section class="Node">
    <point name="position" x="-100" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000578"/>
   </section>
  </object>
  <object type="VariableNode" name="A1" id="1000587">
   <section class="Node">
    <point name="position" x="300" y="-160"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000579"/>
   </section>
  </object>
  <object type="VariableNode" name="A2" id="1000588">
   <section class="Node">
    <point name="position" x="300" y="-60"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000580"/>
   </section>
  </object>
  <object type="VariableNode" name="A3" id="1000589">
   <section class="Node">
    <point name="position" x="300" y="60"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000581"/>
   </section>
  </object>
  <object type="VariableNode" name="A4" id="1000590">
   <section class="Node">
    <point name="position" x="300" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000582"/>
   </section>
  </object>
  <object type="VariableNode" name="H1" id="1000591">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000592">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">15</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000594">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000584"/>
    <reference name="variable1" id="1000585"/>
    <reference name="variable2" id="1000591"/>
    <ints name="shape">20 20 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000596">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000591"/>
    <reference name="variable1" id="1000587"/>
    <reference name="variable2" id="1000592"/>
    <ints name="shape">20 20 15</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000598">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000592"/>
    <reference name="variable1" id="1000586"/>
    <reference name="variable2" id="1000588"/>
    <ints name="shape">15 20 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000600">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000592"/>
    <reference name="variable1" id="1000589"/>
    <reference name="variable2" id="1000590"/>
    <ints name="shape">15 20 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-20-states trainer" id="1000593">
  <section class="GraphTrainer">
   <reference name="graph" id="1000583"/>
   <reference name="dataModel" id="1000575"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000595">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000594"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000597">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000596"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000599">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000598"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000601">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000600"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-20-states controller" id="1000602">
  <section class="KatanaController">
   <reference name="graph" id="1000583"/>
   <reference name="arm" id="1000575"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-20-states evaluation" id="1000603">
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
 <object type="KatanaExperiment" name="katana-20-states" id="1000604">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000575"/>
   <reference name="graph" id="1000583"/>
   <reference name="trainer" id="1000593"/>
   <reference name="controller" id="1000602"/>
   <reference name="evaluation" id="1000603"/>
   <string name="description">H1 20, H2 15; 20 observed states</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">2000</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <object type="SimulatedKatana" name="arm as written" id="1000605">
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
  <object type="DataVariable" name="X" id="1000606">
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
  <object type="DataVariable" name="Y" id="1000607">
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
  <object type="DataVariable" name="Z" id="1000608">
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
  <object type="DataVariable" name="A1" id="1000609">
   <section class="DataVariable">
    <string name="quantity">a1</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.116064</double>
    <double name="maximum">6.03269</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A2" id="1000610">
   <section class="DataVariable">
    <string name="quantity">a2</string>
    <int name="timeShift">0</int>
    <double name="minimum">-0.135228</double>
    <double name="maximum">2.168572</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A3" id="1000611">
   <section class="DataVariable">
    <string name="quantity">a3</string>
    <int name="timeShift">0</int>
    <double name="minimum">0.919789</double>
    <double name="maximum">5.195816</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
  <object type="DataVariable" name="A4" id="1000612">
   <section class="DataVariable">
    <string name="quantity">a4</string>
    <int name="timeShift">0</int>
    <double name="minimum">1.108284</double>
    <double name="maximum">5.017726</double>
    <int name="states">10</int>
    <bool name="circular">false</bool>
    <enum name="encoding">singleState</enum>
    <double name="decay">1</double>
    <enum name="decoder">mean</enum>
   </section>
  </object>
 </object>
 <object type="FactorGraph" name="katana-as-written graph" id="1000613">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000614">
   <section class="Node">
    <point name="position" x="-300" y="-80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000606"/>
   </section>
  </object>
  <object type="VariableNode" name="Y" id="1000615">
   <section class="Node">
    <point name="position" x="-300" y="80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000607"/>
   </section>
  </object>
  <object type="VariableNode" name="Z" id="1000616">
   <section class="Node">
    <point name="position" x="-100" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000608"/>
   </section>
  </object>
  <object type="VariableNode" name="A1" id="1000617">
   <section class="Node">
    <point name="position" x="300" y="-160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000609"/>
   </section>
  </object>
  <object type="VariableNode" name="A2" id="1000618">
   <section class="Node">
    <point name="position" x="300" y="-60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000610"/>
   </section>
  </object>
  <object type="VariableNode" name="A3" id="1000619">
   <section class="Node">
    <point name="position" x="300" y="60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000611"/>
   </section>
  </object>
  <object type="VariableNode" name="A4" id="1000620">
   <section class="Node">
    <point name="position" x="300" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000612"/>
   </section>
  </object>
  <object type="VariableNode" name="H1" id="1000621">
   <section class="Node">
    <point name="position" x="-150" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">20</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="H2" id="1000622">
   <section class="Node">
    <point name="position" x="80" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">15</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="F1" id="1000624">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000614"/>
    <reference name="variable1" id="1000615"/>
    <reference name="variable2" id="1000621"/>
    <ints name="shape">10 10 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000626">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000621"/>
    <reference name="variable1" id="1000617"/>
    <reference name="variable2" id="1000622"/>
    <ints name="shape">20 10 15</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000628">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000622"/>
    <reference name="variable1" id="1000616"/>
    <reference name="variable2" id="1000618"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000630">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000622"/>
    <reference name="variable1" id="1000619"/>
    <reference name="variable2" id="1000620"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-as-written trainer" id="1000623">
  <section class="GraphTrainer">
   <reference name="graph" id="1000613"/>
   <reference name="dataModel" id="1000605"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000625">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000624"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000627">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000626"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000629">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000628"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000631">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000630"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-as-written controller" id="1000632">
  <section class="KatanaController">
   <reference name="graph" id="1000613"/>
   <reference name="arm" id="1000605"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">1</double>
   <enum name="targetEncoding">singleState</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-as-written evaluation" id="1000633">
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
 <object type="KatanaExperiment" name="katana-as-written" id="1000634">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000605"/>
   <reference name="graph" id="1000613"/>
   <reference name="trainer" id="1000623"/>
   <reference name="controller" id="1000632"/>
   <reference name="evaluation" id="1000633"/>
   <string name="description">H1 20, H2 15, 200 rounds; the controller of section 3.7.3 as written: single-state target, codes of decay 1, angles decoded by the mean</string>
   <int name="trainingPoints">20000</int>
   <int name="trainingRounds">200</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
