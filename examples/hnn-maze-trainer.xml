<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000204" rootId="1000302" dataRevision="642d00b0-182f-4336-bdb1-6b01d1fd3102">
 <object type="MazeWorld" name="maze" id="1000303">
  <section class="NavigationWorld">
   <double name="trainingNoise">0</double>
   <double name="evaluationNoise">0</double>
   <int name="positionCount">36</int>
   <int name="actionCount">4</int>
  </section>
  <section class="MazeWorld">
   <int name="width">6</int>
   <int name="height">6</int>
   <double name="loopFraction">0.15</double>
   <int64 name="seed">5</int64>
   <string name="mazeText">#############
#       #   #
# # # ### # #
# # #     # #
# # ####### #
# #         #
# # ##### # #
# #       # #
# # # ### # #
# # #   #   #
# ##### # ###
#       #   #
#############
</string>
  </section>
 </object>
 <object type="FactorGraph" name="hnn" id="1000304">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-12,maxiter=200,damping=0,threads=1,loopy=1]</string>
  </section>
  <object type="HnnPositionNode" name="position" id="1000305">
   <section class="Node">
    <point name="position" x="0" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="destination" id="1000306">
   <section class="Node">
    <point name="position" x="680" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnActionNode" name="A" id="1000307">
   <section class="Node">
    <point name="position" x="170" y="300"/>
   </section>
   <section class="VariableNode">
    <int name="states">4</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(0)" id="1000308">
   <section class="Node">
    <point name="position" x="0" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(0)" id="1000309">
   <section class="Node">
    <point name="position" x="680" y="-0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(0)" id="1000310">
   <section class="Node">
    <point name="position" x="340" y="-0"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnInstructionNode" name="g(0)" id="1000311">
   <section class="Node">
    <point name="position" x="340" y="-150"/>
   </section>
   <section class="VariableNode">
    <int name="states">36</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(1)" id="1000312">
   <section class="Node">
    <point name="position" x="0" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(1)" id="1000313">
   <section class="Node">
    <point name="position" x="680" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(1)" id="1000314">
   <section class="Node">
    <point name="position" x="340" y="-300"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnInstructionNode" name="g(1)" id="1000315">
   <section class="Node">
    <point name="position" x="340" y="-450"/>
   </section>
   <section class="VariableNode">
    <int name="states">18</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnPositionNode" name="P(2)" id="1000316">
   <section class="Node">
    <point name="position" x="0" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnDestinationNode" name="D(2)" id="1000317">
   <section class="Node">
    <point name="position" x="680" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnSubgoalNode" name="S(2)" id="1000318">
   <section class="Node">
    <point name="position" x="340" y="-600"/>
   </section>
   <section class="VariableNode">
    <int name="states">6</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
   <section class="HnnVariableNode">
    <int name="level">2</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(-1)" id="1000319">
   <section class="Node">
    <point name="position" x="0" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000308"/>
    <reference name="variable1" id="1000305"/>
    <ints name="shape">36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(-1)" id="1000320">
   <section class="Node">
    <point name="position" x="680" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000309"/>
    <reference name="variable1" id="1000306"/>
    <ints name="shape">36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">-1</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(0)" id="1000321">
   <section class="Node">
    <point name="position" x="0" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000312"/>
    <reference name="variable1" id="1000308"/>
    <ints name="shape">18 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(0)" id="1000322">
   <section class="Node">
    <point name="position" x="680" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000313"/>
    <reference name="variable1" id="1000309"/>
    <ints name="shape">18 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnPositionMapNode" name="V(1)" id="1000323">
   <section class="Node">
    <point name="position" x="0" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000316"/>
    <reference name="variable1" id="1000312"/>
    <ints name="shape">6 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnDestinationMapNode" name="W(1)" id="1000324">
   <section class="Node">
    <point name="position" x="680" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000317"/>
    <reference name="variable1" id="1000313"/>
    <ints name="shape">6 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(2)" id="1000325">
   <section class="Node">
    <point name="position" x="510" y="-600"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000318"/>
    <reference name="variable1" id="1000317"/>
    <ints name="shape">6 6</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">2</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnInstructorNode" name="F(1)" id="1000326">
   <section class="Node">
    <point name="position" x="170" y="-450"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000315"/>
    <reference name="variable1" id="1000312"/>
    <reference name="variable2" id="1000318"/>
    <ints name="shape">18 18 6</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(1)" id="1000327">
   <section class="Node">
    <point name="position" x="510" y="-300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000314"/>
    <reference name="variable1" id="1000313"/>
    <reference name="variable2" id="1000315"/>
    <ints name="shape">18 18 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">1</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnInstructorNode" name="F(0)" id="1000328">
   <section class="Node">
    <point name="position" x="170" y="-150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000311"/>
    <reference name="variable1" id="1000308"/>
    <reference name="variable2" id="1000314"/>
    <ints name="shape">36 36 18</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
  </object>
  <object type="HnnSumNode" name="+(0)" id="1000329">
   <section class="Node">
    <point name="position" x="510" y="-0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000310"/>
    <reference name="variable1" id="1000309"/>
    <reference name="variable2" id="1000311"/>
    <ints name="shape">36 36 36</ints>
    <bool name="cpd">false</bool>
   </section>
   <section class="HnnFactorNode">
    <int name="level">0</int>
   </section>
   <section class="HnnSumNode">
    <double name="destinationWeight">0.9</double>
   </section>
  </object>
  <object type="HnnActionInstructorNode" name="G" id="1000330">
   <section class="Node">
    <point name="position" x="170" y="150"/>
   </section>
   <section class="FactorNode">
    <int name="connections">3</int>
    <reference name="variable0" id="1000307"/>
    <reference name="variable1" id="1000308"/>
    <reference name="variable2" id="1000310"/>
    <ints name="shape">4 36 36</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <object type="HnnTrainer" name="hnn trainer" id="1000331">
  <section class="HnnTrainer">
   <reference name="graph" id="1000304"/>
   <reference name="world" id="1000303"/>
   <int64 name="trainingSteps">70000</int64>
   <int64 name="evaluationInterval">2000</int64>
   <int64 name="phaseTwoStart">35000</int64>
   <int name="randomActions">3</int>
   <int name="stepsPerGoal">72</int>
   <int64 name="seed">1</int64>
   <int64 name="stepsTrained">0</int64>
  </section>
  <object type="HnnMapTrainer" name="train V(-1)" id="1000332">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000319"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.005</double>
    <double name="decayPhaseOne">0.01</double>
    <double name="decayPhaseTwo">0.01</double>
    <double name="incrementPhaseOne">0.006</double>
    <double name="incrementPhaseTwo">0.0002</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(-1)" id="1000333">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000320"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.005</double>
    <double name="decayPhaseOne">0.1</double>
    <double name="decayPhaseTwo">0.1</double>
    <double name="incrementPhaseOne">0.006</double>
    <double name="incrementPhaseTwo">0.0002</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train V(0)" id="1000334">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000321"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.002</double>
    <double name="decayPhaseOne">0.88</double>
    <double name="decayPhaseTwo">0.4</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(0)" id="1000335">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000322"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.002</double>
    <double name="decayPhaseOne">0.88</double>
    <double name="decayPhaseTwo">0.4</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train V(1)" id="1000336">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000323"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.001</double>
    <double name="decayPhaseOne">0.95</double>
    <double name="decayPhaseTwo">0.6</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnMapTrainer" name="train W(1)" id="1000337">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000324"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnMapTrainer">
    <double name="statisticsRate">0.001</double>
    <double name="decayPhaseOne">0.95</double>
    <double name="decayPhaseTwo">0.6</double>
    <double name="incrementPhaseOne">0.0015</double>
    <double name="incrementPhaseTwo">0.0001</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train F(0)" id="1000338">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000328"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.00015</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train F(1)" id="1000339">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000326"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.003</double>
   </section>
  </object>
  <object type="HnnInstructorTrainer" name="train G" id="1000340">
   <section class="HnnNodeTrainer">
    <reference name="node" id="1000330"/>
    <bool name="enabled">true</bool>
   </section>
   <section class="HnnInstructorTrainer">
    <double name="rate">0.05</double>
   </section>
  </object>
 </object>
 <gui/>
</fgcontrol-setup>
