<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000303" rootId="1000635" dataRevision="b6545def-bc7c-40e7-ab47-bad8447783bd">
 <object type="SerialKatana" name="arm" id="1000636">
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
  <section class="SerialKatana">
   <string name="devicePath">/tmp/fgc-katana</string>
   <int name="replyTimeoutMilliseconds">200</int>
  </section>
  <object type="DataVariable" name="X" id="1000637">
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
  <object type="DataVariable" name="Y" id="1000638">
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
  <object type="DataVariable" name="Z" id="1000639">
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
  <object type="DataVariable" name="A1" id="1000640">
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
  <object type="DataVariable" name="A2" id="1000641">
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
  <object type="DataVariable" name="A3" id="1000642">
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
  <object type="DataVariable" name="A4" id="1000643">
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
 <object type="FactorGraph" name="katana-serial graph" id="1000644">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="X" id="1000645">
   <section class="Node">
    <point name="position" x="-300" y="-80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000637"/>
   </section>
  </object>
  <object type="VariableNode" name="Y" id="1000646">
   <section class="Node">
    <point name="position" x="-300" y="80"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000638"/>
   </section>
  </object>
  <object type="VariableNode" name="Z" id="1000647">
   <section class="Node">
    <point name="position" x="-100" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000639"/>
   </section>
  </object>
  <object type="VariableNode" name="A1" id="1000648">
   <section class="Node">
    <point name="position" x="300" y="-160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000640"/>
   </section>
  </object>
  <object type="VariableNode" name="A2" id="1000649">
   <section class="Node">
    <point name="position" x="300" y="-60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000641"/>
   </section>
  </object>
  <object type="VariableNode" name="A3" id="1000650">
   <section class="Node">
    <point name="position" x="300" y="60"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000642"/>
   </section>
  </object>
  <object type="VariableNode" name="A4" id="1000651">
   <section class="Node">
    <point name="position" x="300" y="160"/>
   </section>
   <section class="VariableNode">
    <int name="states">10</int>
    <bool name="observed">true</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="1000643"/>
   </section>
  </object>
  <object type="VariableNode" name="H1" id="1000652">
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
  <object type="VariableNode" name="H2" id="1000653">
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
  <object type="FactorNode" name="F1" id="1000655">
   <section class="Node">
    <point name="position" x="-250" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000645"/>
    <reference name="variable1" id="1000646"/>
    <reference name="variable2" id="1000652"/>
    <ints name="shape">10 10 20</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F2" id="1000657">
   <section class="Node">
    <point name="position" x="76.66666666666667" y="66.66666666666666"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000652"/>
    <reference name="variable1" id="1000648"/>
    <reference name="variable2" id="1000653"/>
    <ints name="shape">20 10 15</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F3" id="1000659">
   <section class="Node">
    <point name="position" x="93.33333333333333" y="153.33333333333334"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000653"/>
    <reference name="variable1" id="1000647"/>
    <reference name="variable2" id="1000649"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="F4" id="1000661">
   <section class="Node">
    <point name="position" x="226.66666666666666" y="223.33333333333331"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000653"/>
    <reference name="variable1" id="1000650"/>
    <reference name="variable2" id="1000651"/>
    <ints name="shape">15 10 10</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="GraphTrainer" name="katana-serial trainer" id="1000654">
  <section class="GraphTrainer">
   <reference name="graph" id="1000644"/>
   <reference name="dataModel" id="1000636"/>
   <int name="firstDataPoint">-1</int>
   <int name="lastDataPoint">-1</int>
   <int name="rounds">10</int>
   <int name="stepsDone">0</int>
   <int name="nextBatchTrainer">0</int>
   <doubles name="logLikelihoodHistory"/>
  </section>
  <object type="EMTrainer" name="EM F1" id="1000656">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000655"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F2" id="1000658">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000657"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F3" id="1000660">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000659"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
  <object type="EMTrainer" name="EM F4" id="1000662">
   <section class="AbstractTrainer">
    <reference name="factor" id="1000661"/>
    <bool name="enabled">true</bool>
    <int name="updates">0</int>
   </section>
   <section class="EMTrainer">
    <double name="minimumEntry">1e-09</double>
   </section>
  </object>
 </object>
 <object type="KatanaController" name="katana-serial controller" id="1000663">
  <section class="KatanaController">
   <reference name="graph" id="1000644"/>
   <reference name="arm" id="1000636"/>
   <int name="iterations">5</int>
   <double name="assumedChangeDegrees">17</double>
   <double name="angleDecay">0.5</double>
   <enum name="targetEncoding">linear</enum>
  </section>
 </object>
 <object type="KatanaEvaluation" name="katana-serial evaluation" id="1000664">
  <section class="KatanaEvaluation">
   <int name="targetCount">20</int>
   <int64 name="targetSeed">1</int64>
   <double name="moveSeconds">0.3</double>
   <double name="secondsPerTarget">10</double>
   <double name="toleranceMillimetres">5</double>
   <double name="progressMillimetres">1</double>
   <int name="patienceDecisions">5</int>
   <bool name="fixedInterval">true</bool>
  </section>
 </object>
 <object type="KatanaExperiment" name="katana-serial" id="1000665">
  <section class="KatanaExperiment">
   <reference name="arm" id="1000636"/>
   <reference name="graph" id="1000644"/>
   <reference name="trainer" id="1000654"/>
   <reference name="controller" id="1000663"/>
   <reference name="evaluation" id="1000664"/>
   <string name="description">katana-ik over a serial line: 500 points of reaching movements, 40 EM rounds</string>
   <int name="trainingPoints">500</int>
   <int name="trainingRounds">40</int>
   <int64 name="recordingSeed">1</int64>
   <bool name="skipTrainingIfTrained">true</bool>
   <bool name="runBaseline">true</bool>
  </section>
 </object>
 <gui/>
</fgcontrol-setup>
